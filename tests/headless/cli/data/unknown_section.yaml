name: "unknown section"
duration: 1
feedbak:
  plugin: none
