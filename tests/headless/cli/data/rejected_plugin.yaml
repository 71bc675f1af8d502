name: "broken plugin"
duration: 1
controller:
  plugin: fixture_future
