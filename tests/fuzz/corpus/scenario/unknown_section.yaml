devce:
  plugin: replay
