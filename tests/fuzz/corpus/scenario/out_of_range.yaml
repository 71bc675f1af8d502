rate_hz: 50
filter:
  window: 0
