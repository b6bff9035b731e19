# kernel/kernel.mk: build the C99 kernel as a static and a shared library (included by Makefile).

KERNEL_SRC := $(sort $(wildcard kernel/src/*.c))
KERNEL_HDR := $(wildcard kernel/include/phaseguard/*.h) $(wildcard kernel/src/*.h)
BUILD ?= build
CC ?= cc

# the flags of STYLE.md; the floating-point ones are in kernel/fp-flags (the cffi extension and the
# benchmark read them too): -ffp-contract=off keeps the binary equal to what was analysed;
# -fno-math-errno lets sqrt be the bare instruction (same correctly rounded value; the kernel never
# reads errno) so that pg_window_psi's blocks vectorise
PG_WARN := -std=c99 -pedantic -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow \
  -Wstrict-prototypes -Wmissing-prototypes -Wcast-qual -Wfloat-equal -Wdouble-promotion \
  -Wvla -Werror
PG_FP := $(strip $(file < kernel/fp-flags))
PG_OPT ?= -O2
PG_CFLAGS := $(PG_WARN) $(PG_FP) $(PG_OPT) -fPIC -Ikernel/include
PG_FLAGS_STR := $(PG_OPT) $(PG_FP) -std=c99

KERNEL_OBJ := $(patsubst kernel/src/%.c,$(BUILD)/kernel/%.o,$(KERNEL_SRC))
LIB_STATIC := $(BUILD)/lib/libphaseguard.a
LIB_SHARED := $(BUILD)/lib/libphaseguard.so

# symbols the kernel may not pull in: no heap, no stdio, no exit
PG_FORBIDDEN := malloc calloc realloc free printf fprintf sprintf snprintf puts putchar exit abort

# the compiler and flags the objects were built with, rewritten only when they change: a new CC
# or PG_OPT (make bench PG_OPT=...) rebuilds the objects instead of reusing the former build
PG_FLAGS_STAMP := $(BUILD)/kernel/flags.txt
$(PG_FLAGS_STAMP): pg-flags-check
	@mkdir -p $(dir $@)
	@echo '$(CC) $(PG_CFLAGS)' | cmp -s - $@ || echo '$(CC) $(PG_CFLAGS)' > $@

.PHONY: pg-flags-check
pg-flags-check:

$(BUILD)/kernel/%.o: kernel/src/%.c $(KERNEL_HDR) $(PG_FLAGS_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(PG_CFLAGS) '-DPG_BUILD_FLAGS="$(CC) $(PG_FLAGS_STR)"' -c $< -o $@

$(LIB_STATIC): $(KERNEL_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^

$(LIB_SHARED): $(KERNEL_OBJ)
	@mkdir -p $(dir $@)
	$(CC) -shared -o $@ $^ -lm

.PHONY: lib lib-check
lib: $(LIB_STATIC) $(LIB_SHARED) lib-check

lib-check: $(LIB_STATIC) $(LIB_SHARED)
	@bad=$$(nm -u $(LIB_STATIC) $(LIB_SHARED) | awk '{print $$NF}' | sed 's/@.*//' | \
	  grep -x -E '$(shell echo $(PG_FORBIDDEN) | tr ' ' '|')' | sort -u); \
	if [ -n "$$bad" ]; then echo "kernel uses forbidden symbols: $$bad"; exit 1; fi; \
	echo "lib-check: no heap, stdio or exit symbols in the kernel"
