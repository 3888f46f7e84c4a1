# Shared by scripts/demo and scripts/test: install what is missing, configure, build.
# Sourced, not run.
set -euo pipefail

HEXPEN_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

hexpen_missing_packages() {
  local pkg missing=()
  while read -r pkg; do
    pkg=${pkg%%#*}
    pkg=${pkg//[[:space:]]/}
    [ -n "$pkg" ] || continue
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done < "$HEXPEN_ROOT/scripts/packages.txt"
  echo "${missing[@]:-}"
}

# Installs the missing Debian packages when root; otherwise prints the line to run and fails.
hexpen_ensure_packages() {
  local missing
  missing=$(hexpen_missing_packages)
  [ -n "$missing" ] || return 0
  if [ "$(id -u)" -eq 0 ]; then
    echo "hexpen: installing missing packages: $missing" >&2
    apt-get update
    # shellcheck disable=SC2086
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $missing
  else
    echo "hexpen: missing Debian packages; install them with:" >&2
    echo "  sudo apt-get install $missing" >&2
    exit 1
  fi
}

# hexpen_build BUILD_DIR [extra cmake arguments...]
hexpen_build() {
  local dir=$1
  shift
  local jobs
  jobs=$(nproc 2>/dev/null || echo 2)
  cmake -S "$HEXPEN_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@"
  cmake --build "$dir" -j "$jobs"
}

# Runs a command with an X display: the real one if there is one, else a virtual one.
hexpen_with_display() {
  if [ -n "${DISPLAY:-}" ]; then
    "$@"
  else
    xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
  fi
}
