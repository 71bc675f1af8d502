duration: fast
rate_hz: 1.5
