# Sourced by the two-process DDS tests (dds_two_process.sh, dds_security.sh).
# logged_run OUT CMD...: runs CMD with its stdout and stderr in the file OUT, then shows OUT;
# its exit code is in $rc (a failing CMD does not end the calling `set -e` script).
logged_run() {
  local out=$1
  shift
  set +e
  "$@" > "$out" 2>&1
  rc=$?
  set -e
  cat "$out"
}
