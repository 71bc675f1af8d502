name: "csv times"
duration: 1
device: { plugin: replay, file: nonincreasing_stylus.csv }
