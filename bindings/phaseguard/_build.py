"""cffi builder (API mode): the curated declarations of bindings/phaseguard.cdef.h, compiled
against the real public header and the kernel sources, with the kernel's own flags."""

from pathlib import Path

from cffi import FFI

ROOT = Path(__file__).resolve().parents[2]
KERNEL = ROOT / "kernel"

# the kernel's own floating-point flags (kernel/fp-flags, read by kernel/kernel.mk too), so the
# extension computes what was analysed
FLAGS = ["-std=c99", "-O2", *(KERNEL / "fp-flags").read_text().split()]

ffibuilder = FFI()
ffibuilder.cdef((ROOT / "bindings" / "phaseguard.cdef.h").read_text())
ffibuilder.set_source(
    "phaseguard._pg",
    '#include "phaseguard/phaseguard.h"',
    sources=[str(p.relative_to(ROOT)) for p in sorted((KERNEL / "src").glob("*.c"))],
    include_dirs=[str((KERNEL / d).relative_to(ROOT)) for d in ("include", "src")],
    extra_compile_args=[*FLAGS, f'-DPG_BUILD_FLAGS="cc {" ".join(FLAGS)} (cffi)"'],
    libraries=["m"],
)

if __name__ == "__main__":
    ffibuilder.compile(verbose=True)
