name: "typo"
controller:
  plugin: admittance
  stifness: [500, 500, 500]
