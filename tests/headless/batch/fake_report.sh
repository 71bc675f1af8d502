#!/bin/sh
# Stand-in for teleop-report in tests: records that it ran on the folder given.
echo "fake report of $1" > "$1/report.html"
