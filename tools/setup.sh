#!/usr/bin/env bash
# Installs everything phaseguard needs, idempotently: Debian packages (as root; otherwise prints
# the apt command), a virtual environment .venv with the pinned pip packages, the phaseguard
# package itself (which compiles the cffi extension from the kernel sources), and the prover
# configuration for Frama-C/WP. Safe to run again: each step checks before it acts.
set -euo pipefail
cd "$(dirname "$0")/.."

# one setup at a time (several shells may build the extension at once)
exec 9>.setup.lock
flock 9

DEBIAN_PACKAGES=(build-essential pkg-config cmake frama-c-base why3 z3 cvc5 cppcheck clang-19
  llvm-19 clang-tools-19 libclang-rt-19-dev gcovr libeigen3-dev valgrind chromium poppler-utils
  fonts-dejavu-core)

say() { printf 'setup: %s\n' "$*" >&2; }

# ---- Debian packages -------------------------------------------------------------------------
missing=()
for p in "${DEBIAN_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  if [ "$(id -u)" = "0" ]; then
    say "installing Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    # wait for another apt/dpkg run (e.g. a parallel setup) instead of failing on its lock
    apt_wait=(-o DPkg::Lock::Timeout=900)
    apt-get "${apt_wait[@]}" update -qq >&2
    apt-get "${apt_wait[@]}" install -y -qq --no-install-recommends "${missing[@]}" >&2
  else
    say "not root: run this, then run setup again:"
    echo "sudo apt-get install -y ${missing[*]}"
  fi
else
  say "Debian packages present"
fi

# ---- virtual environment and pinned Python packages -----------------------------------------
PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  say "creating .venv"
  "$PY" -m venv .venv
fi
stamp=.venv/.requirements.sha256
want=$(sha256sum requirements.txt | cut -d' ' -f1)
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  say "installing pinned Python packages"
  .venv/bin/python -m pip install -q --upgrade "pip==26.3" >&2
  .venv/bin/python -m pip install -q -r requirements.txt >&2
  echo "$want" > "$stamp"
else
  say "Python packages up to date"
fi

# ---- the phaseguard package (compiles the kernel into the cffi extension) --------------------
kstamp=.venv/.kernel.sha256
kwant=$(cat kernel/include/phaseguard/*.h kernel/src/* kernel/fp-flags bindings/phaseguard/*.py \
  bindings/*.h pyproject.toml 2>/dev/null | sha256sum | cut -d' ' -f1)
if [ ! -f "$kstamp" ] || [ "$(cat "$kstamp")" != "$kwant" ] || \
   ! .venv/bin/python -c "import phaseguard._pg" 2>/dev/null; then
  say "building and installing the phaseguard package"
  .venv/bin/python -m pip install -q --no-build-isolation --no-deps -e . >&2
  echo "$kwant" > "$kstamp"
else
  say "phaseguard package up to date"
fi

# ---- provers for Frama-C/WP (why3 configuration with cvc5 and the z3-solver wheel) -----------
if [ -x proofs/setup-provers.sh ]; then
  proofs/setup-provers.sh >&2
fi
say "done"
