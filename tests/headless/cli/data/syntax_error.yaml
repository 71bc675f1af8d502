name: "syntax"
controller:
  plugin: admittance
  stiffness: [500, 500, 500
duration: 1
