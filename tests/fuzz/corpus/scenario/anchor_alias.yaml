base: &b {force_limit: 20}
safety: *b
