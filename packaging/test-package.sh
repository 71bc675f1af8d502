#!/usr/bin/env bash
# test-package.sh BUILD_DIR -- builds the packages of a built tree and checks them as a user gets
# them (ctest `package`, label `package`):
#   1. cpack -G "DEB;TGZ" in BUILD_DIR;
#   2. the .deb, extracted with dpkg-deb -x into a random temporary root, and the tarball,
#      unpacked into another random folder and then moved (it must not care where it lives):
#      --version, teleop-remote --version and its refusal of a non-dds scenario, --list-plugins (every plugin loaded from inside the unpacked tree, none FAILED),
#      the installed scenario ideal-wall-demo headless, and a scenario from the user's XDG
#      scenario folder by bare name -- each exit 0; the batch report lib/teleop-console/
#      teleop-report on a one-trial batch made from the ideal-wall-demo run (no display: the
#      offscreen Qt platform); every ELF file resolves its libraries and has only
#      $ORIGIN-relative RPATHs;
#   3. desktop-file-validate, appstreamcli validate --no-net, and lintian (errors fail).
# Works with or without the GUI library (lib/teleop-console/libteleop-gui.so): nothing here runs
# it, but when it is there it must be in that private folder, never on the linker path (lib/).
set -euo pipefail

build=$(cd "${1:?usage: test-package.sh BUILD_DIR}" && pwd)
fail() { echo "test-package: FAIL: $*" >&2; exit 1; }
t0=$SECONDS
step() { echo "== [$((SECONDS - t0)) s] $*"; }
for tool in cpack dpkg-deb readelf ldd desktop-file-validate appstreamcli lintian; do
  command -v "$tool" >/dev/null || fail "$tool not found (run packaging/install-deps.sh)"
done

work=$(mktemp -d "${TMPDIR:-/tmp}/teleop-pkg.XXXXXX")
trap 'rm -rf "$work"' EXIT
# A clean environment: no display (never the GUI), no plugin/resource overrides, a private
# XDG data home holding the user's scenario folder.
unset DISPLAY WAYLAND_DISPLAY TELEOP_PLUGIN_PATH TELEOP_RESOURCES_DIR
export HOME="$work/home" XDG_DATA_HOME="$work/home/.local/share"
mkdir -p "$XDG_DATA_HOME"

step "cpack (DEB, TGZ)"
out="$work/packages"
( cd "$build" && cpack --config CPackConfig.cmake -G "DEB;TGZ" -B "$out" ) > "$work/cpack.log" 2>&1 \
  || { cat "$work/cpack.log"; fail "cpack failed"; }
grep -i "warning" "$work/cpack.log" || true
deb=$(ls "$out"/*.deb) && tgz=$(ls "$out"/*.tar.gz) || fail "cpack made no .deb / .tar.gz"
mkdir -p "$build/packages" && cp "$deb" "$tgz" "$build/packages/"
ls -l "$deb" "$tgz"
dpkg-deb -f "$deb" Package Version Architecture Installed-Size Depends

# check_tree ROOT PREFIX: runs the console found at ROOT/PREFIX/bin as a user would.
check_tree() {
  local root=$1 prefix=$2 exe="$1/$2/bin/teleop-console" log
  [ -x "$exe" ] || fail "$exe missing"
  local canon_root; canon_root=$(cd "$root" && pwd -P)

  "$exe" --version > "$work/version.txt" || fail "--version exited $?"
  head -1 "$work/version.txt" | grep -Eq '^teleop-console [0-9]+\.[0-9]+\.[0-9]+$' \
    || fail "--version prints '$(head -1 "$work/version.txt")'"

  # The robot-side server of networked runs (docs/network.md): it loads the plugins from this
  # tree and refuses a scenario that does not use the dds transport, naming the key.
  local remote="$root/$prefix/bin/teleop-remote"
  [ -x "$remote" ] || fail "$remote missing"
  "$remote" --version | grep -Eq '^teleop-remote [0-9]+\.[0-9]+\.[0-9]+$' || fail "teleop-remote --version"
  local rc=0
  (cd "$work" && "$remote" --scenario ideal-wall-demo --seconds 1) > "$work/remote.txt" 2>&1 || rc=$?
  [ "$rc" -eq 2 ] && grep -q "key 'transport.plugin'" "$work/remote.txt" \
    || { cat "$work/remote.txt"; fail "teleop-remote on a local-transport scenario exited $rc"; }
  echo "   teleop-remote: $(head -1 "$work/remote.txt" | cut -c1-100)"

  log="$work/list.txt"
  "$exe" --headless --list-plugins > "$log" 2>&1 || { cat "$log"; fail "--list-plugins exited $?"; }
  grep -q ' FAILED ' "$log" && { cat "$log"; fail "a plugin failed to load"; }
  local loaded; loaded=$(grep -c ' loaded ' "$log" || true)
  [ "$loaded" -ge 5 ] || { cat "$log"; fail "only $loaded plugins loaded"; }
  # Every plugin comes from the unpacked tree -- never from the build tree it was made from.
  if grep ' loaded ' "$log" | grep -v " $canon_root/"; then fail "plugins loaded from outside $canon_root"; fi
  grep -q "$build" "$log" && { cat "$log"; fail "search path mentions the build tree"; }
  echo "   $loaded plugins loaded from $canon_root"

  (cd "$work" && "$exe" --headless --quiet --scenario ideal-wall-demo --out "$work/run-installed") \
    || fail "installed scenario ideal-wall-demo exited $?"
  [ -s "$work/run-installed/metrics.json" ] || fail "ideal-wall-demo wrote no metrics.json"
  grep -q '"outcome": *"success"' "$work/run-installed/metrics.json" || fail "ideal-wall-demo did not succeed"

  # The batch report, as the console runs it after a batch: a one-trial batch from that run.
  local report="$root/$prefix/lib/teleop-console/teleop-report" batch="$work/batch"
  [ -x "$report" ] || fail "$report missing"
  mkdir -p "$batch/trials/C-demo"
  cp -r "$work/run-installed" "$batch/trials/C-demo/seed-1"
  printf 'scenario,trial,seed,outcome,md_N,delta_fmax_N\nC-demo,0,1,success,1.5,2.5\n' \
    > "$batch/results.csv"
  printf '{"batch": {"scenarios": ["C-demo"], "trials": 1, "base_seed": 1, "shard": null, "jobs": 1, "version": "%s"}, "scenarios": {}}\n' \
    "$(head -1 "$work/version.txt" | cut -d' ' -f2)" > "$batch/summary.json"
  rc=0
  (cd "$work" && env -u QT_QPA_PLATFORM "$report" "$batch") > "$work/report.txt" 2>&1 || rc=$?
  [ "$rc" -eq 0 ] || { cat "$work/report.txt"; fail "installed teleop-report exited $rc"; }
  for f in report.html figures/force-C-demo.png figures/chalk-C-demo.png; do
    [ -s "$batch/$f" ] || { cat "$work/report.txt"; fail "teleop-report wrote no $f"; }
  done
  echo "   teleop-report: $(tail -1 "$work/report.txt")"
  rm -rf "$batch"

  # The user's scenario folder is searched before the installed scenarios.
  local user="$XDG_DATA_HOME/teleop-console/scenarios"
  mkdir -p "$user"
  cp "$root/$prefix/share/teleop-console/scenarios/ideal-wall-demo-stylus.csv" "$user/"
  sed -e 's/^name: .*/name: "User copy"/' -e 's/^duration: .*/duration: 4.0/' \
    "$root/$prefix/share/teleop-console/scenarios/ideal-wall-demo.yaml" > "$user/my-demo.yaml"
  (cd "$work" && "$exe" --headless --quiet --scenario my-demo --out "$work/run-user") \
    || fail "user scenario my-demo exited $?"
  grep -q "User copy" "$work/run-user/metrics.json" || fail "my-demo did not come from $user"
  rm -rf "$user" "$work/run-installed" "$work/run-user"

  # The GUI library is private to the console: lib/teleop-console/, not lib/.
  if compgen -G "$root/$prefix/lib/libteleop-gui.so*" > /dev/null; then
    fail "libteleop-gui.so installed in lib/ (it belongs in lib/teleop-console/)"
  fi
  if [ -n "${TELEOP_EXPECT_GUI:-}" ] && [ ! -f "$root/$prefix/lib/teleop-console/libteleop-gui.so" ]; then
    fail "lib/teleop-console/libteleop-gui.so missing"
  fi

  # Every ELF file: libraries resolve, RPATHs are $ORIGIN-relative (relocatable).
  local f rp
  while IFS= read -r -d '' f; do
    head -c 4 "$f" | grep -q 'ELF' || continue
    if ldd "$f" 2>&1 | grep -q 'not found'; then ldd "$f"; fail "$f: unresolved libraries"; fi
    rp=$(readelf -d "$f" | sed -n 's/.*(R\(UN\)\{0,1\}PATH).*\[\(.*\)\]/\2/p')
    for p in ${rp//:/ }; do
      case "$p" in '$ORIGIN'*) ;; *) fail "$f: RPATH entry '$p' is not \$ORIGIN-relative" ;; esac
    done
  done < <(find "$root/$prefix/bin" "$root/$prefix/lib" -type f -print0)
}

step "Debian package, extracted with dpkg-deb -x"
deb_root="$work/deb-root"
dpkg-deb -x "$deb" "$deb_root"
check_tree "$deb_root" usr

step "tarball, unpacked and moved"
mkdir -p "$work/unpack"
tar -xzf "$tgz" -C "$work/unpack"
top=$(ls "$work/unpack")
moved="$work/elsewhere $RANDOM"  # a space in the path, too
mv "$work/unpack/$top" "$moved"
check_tree "$moved" .

step "desktop entry and AppStream metadata"
desktop-file-validate "$deb_root/usr/share/applications/teleop-console.desktop"
appstreamcli validate --no-net "$deb_root"/usr/share/metainfo/*.metainfo.xml
[ -s "$deb_root/usr/share/man/man1/teleop-console.1.gz" ] || fail "man page missing"
[ -s "$deb_root/usr/share/icons/hicolor/scalable/apps/teleop-console.svg" ] || fail "SVG icon missing"

step "lintian"
status=0
lintian --fail-on error --tag-display-limit 0 "$deb" > "$work/lintian.txt" 2>&1 || status=$?
grep -v 'running with root privileges' "$work/lintian.txt" || true
[ "$status" -eq 0 ] || fail "lintian reports errors (exit $status)"
# Fixed by keeping the GUI library private (lib/teleop-console/) without an ldconfig trigger.
# (maintscript-calls-ldconfig stays: docs/packaging.md, "Lintian notes".)
if grep -E 'libteleop-gui|ldconfig-trigger' "$work/lintian.txt"; then
  fail "lintian: the private GUI library or the ldconfig trigger is reported again"
fi
echo "test-package: OK ($(grep -c '^W:' "$work/lintian.txt" || true) lintian warnings)"
