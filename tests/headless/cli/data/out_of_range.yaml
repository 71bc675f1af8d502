name: "out of range"
duration: 1
filter:
  window: 100000
