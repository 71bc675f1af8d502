name: "unknown plugin"
duration: 1
remote:
  plugin: ideal_pont
