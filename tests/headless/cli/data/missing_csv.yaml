name: "missing csv"
duration: 1
device: { plugin: replay, file: no_such_stylus.csv }
