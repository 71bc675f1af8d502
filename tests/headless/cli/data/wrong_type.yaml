name: "wrong type"
duration: 1
controller:
  plugin: admittance
  mass: heavy
