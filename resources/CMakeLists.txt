# resources: scenarios, robots, models
