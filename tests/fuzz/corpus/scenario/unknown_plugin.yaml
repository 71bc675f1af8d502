remote:
  plugin: ideal_pont
