#!/usr/bin/env bash
# Installs every Debian 12 package that Teleop Console needs to build, test, run its GUI and
# package itself. Idempotent: packages already present are skipped by apt. Run as root or with sudo.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # core and engine
  libeigen3-dev libyaml-cpp-dev
  # Qt 6 (plugin SDK on QtCore; GUI on Widgets and OpenGLWidgets) and plots
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libqt6openglwidgets6 qt6-svg-dev
  qt6-qpa-plugins libgl1-mesa-dri libglx-mesa0
  libqcustomplot-dev libqcustomplot2.1-qt6 libgl-dev
  # remote scene, 3D view, robot description
  libsimbody-dev libopenscenegraph-dev libassimp-dev liburdfdom-dev
  # recording, networking, handwriting, input devices
  libhdf5-dev cyclonedds-dev cyclonedds-tools hershey-fonts-data libhersheyfont-dev libspnav-dev
  # DDS Security: the keystore is made and checked with libcrypto (docs/network.md#security)
  libssl-dev
  # tests, benchmarks, GUI tests under a virtual display, test helpers
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth xfonts-base python3 python3-numpy
  python3-h5py
  # tests/headless/slurm: a one-node Slurm cluster on localhost (slurmctld, slurmd, sbatch) and its auth
  slurm-wlm munge
  # sanitizer and fuzzing stages of .ci/run (docs/reliability.md): libFuzzer needs clang and its runtime
  clang-14 libclang-rt-14-dev
  # source hygiene test (tests/style)
  clang-format
  # packaging: man page, desktop/AppStream checks, lintian, shlibdeps, icon rendering (rsvg-convert)
  help2man desktop-file-utils appstream lintian dpkg-dev file librsvg2-bin
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
