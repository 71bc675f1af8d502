name: "bad csv"
duration: 1
device: { plugin: replay, file: bad_stylus.csv }
