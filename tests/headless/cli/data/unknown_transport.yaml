name: "unknown transport"
duration: 1
transport:
  plugin: carrier_pigeon
