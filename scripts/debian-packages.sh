# Sourced by the scripts that set a machine up: installs the Debian packages given that are
# missing (as root), with one apt-get update when any is.
install_missing_packages() {
  local missing=() p
  for p in "$@"; do
    dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "installing Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q
    # dpkg without an fsync per file: the Arm toolchain's libraries for every core are 2.5 GB of
    # small files, and a machine being set up loses nothing if it stops half way.
    apt-get install -y -q --no-install-recommends -o Dpkg::Options::=--force-unsafe-io "${missing[@]}"
  fi
}
