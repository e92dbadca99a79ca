# Sourced by the scripts that need POV-Ray beside blobtex (bench.sh, figures.sh): installs
# POV-Ray 3.7 from Debian when it is missing (through sudo when not root) and builds blobtex
# (Release) in build/release. Run from the repository root.
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
command -v povray >/dev/null || { $SUDO apt-get update && $SUDO apt-get install -y --no-install-recommends povray; }
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build/release
