# The README's commands:
#   make demo    build, then show what glint does
#   make check   the quick tier: the -Werror build and every test but the
#                exhaustive ULP sweeps (those run sampled); about 3 CPU-minutes
#   make test    build with -Werror and run every test; the library alone
#                (GLINT_TOOLS=OFF, no tool package to be found); then the same
#                under AddressSanitizer + UBSan; then the portable-only build;
#                then the fuzz targets (the formula parser for a minute, the
#                option and scene value parsers for 25 s each)
# demo and test install missing system packages first (scripts/deps.sh);
# make, make build and make check never do.
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
BUILD ?= build
SAN_BUILD ?= build-sanitize
PORTABLE_BUILD ?= build-portable
ALONE_BUILD ?= build-alone
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_CLI_SECONDS ?= 25
CMAKE_FLAGS ?=

.PHONY: all deps build demo bench check test test-release test-alone test-sanitize test-portable test-fuzz fuzz install clean

all: build

deps:
	@scripts/deps.sh

build:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

demo: deps
	$(MAKE) build
	@scripts/demo.sh $(BUILD)/glint

# Speed against the peers (about a minute; 'glint bench --quick' for seconds).
bench: build
	$(BUILD)/glint bench
	$(BUILD)/bench_render_frame

# The quick tier: everything but the exhaustive sweeps (label sweep; their
# sampled twins, label sampled, run instead) and the sanitizer pass.
check:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DGLINT_WERROR=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) -LE sweep

test: deps
	$(MAKE) test-release test-alone test-sanitize test-portable test-fuzz

test-release:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DGLINT_WERROR=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The library alone: GLINT_TOOLS=OFF with pkg-config hidden, so that cairo,
# libspng, assimp, SLEEF, OSMesa, cmocka and NLopt cannot be found. Builds
# libglint and its tests (on tests/nocmocka), runs them (the sweeps sampled),
# and the install test: installs into a scratch prefix and builds and runs
# programs against it (pkg-config and find_package). Then checks that the
# library needs nothing beyond the C library and libm.
test-alone:
	cmake -S . -B $(ALONE_BUILD) -DCMAKE_BUILD_TYPE=Release -DGLINT_WERROR=ON -DGLINT_TOOLS=OFF \
	  -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DGLINT_TEST_STRIDE=1021 $(CMAKE_FLAGS)
	cmake --build $(ALONE_BUILD) -j $(JOBS)
	ctest --test-dir $(ALONE_BUILD) --output-on-failure -j $(JOBS) -LE sampled
	@readelf -d $(ALONE_BUILD)/libglint.so | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' >$(ALONE_BUILD)/needed.txt
	@if grep -vE '^(libc|libm|libpthread)\.so\.[0-9]+$$' $(ALONE_BUILD)/needed.txt; then \
	  echo "test-alone: libglint.so needs more than libc and libm (above)"; exit 1; fi
	@echo "test-alone: libglint.so needs $$(tr '\n' ' ' <$(ALONE_BUILD)/needed.txt)"

# Everything again with the sanitizers (exhaustive sweeps sampled: every
# 127th float).
test-sanitize:
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLINT_WERROR=ON -DGLINT_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build $(SAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=abort_on_error=1:detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(SAN_BUILD) --output-on-failure -j $(JOBS)

# The build without the x86 kernels (GLINT_SIMD=OFF): the lobe tests.
test-portable:
	cmake -S . -B $(PORTABLE_BUILD) -DCMAKE_BUILD_TYPE=Release -DGLINT_WERROR=ON -DGLINT_SIMD=OFF -DGLINT_TEST_STRIDE=251 $(CMAKE_FLAGS)
	cmake --build $(PORTABLE_BUILD) -j $(JOBS)
	ctest --test-dir $(PORTABLE_BUILD) --output-on-failure -j $(JOBS) -L lobe

# The fuzz targets (clang, libFuzzer, ASan + UBSan) on the committed seeds
# (new finds go into the build's own corpus): the formula parser for
# FUZZ_SECONDS, the option parser and the scene value parsers for
# FUZZ_CLI_SECONDS each; a crash, leak or sanitizer report fails.
test-fuzz:
	CC=clang cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLINT_FUZZ=ON -DGLINT_TESTS=OFF $(CMAKE_FLAGS)
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz_formula fuzz_options fuzz_values
	mkdir -p $(FUZZ_BUILD)/corpus
	ASAN_OPTIONS=detect_leaks=1 $(FUZZ_BUILD)/fuzz_formula -max_total_time=$(FUZZ_SECONDS) \
	  -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 $(FUZZ_BUILD)/corpus tests/fuzz/corpus
	# the option parser and the scene value parsers: FUZZ_CLI_SECONDS each
	for t in options values; do mkdir -p $(FUZZ_BUILD)/corpus_$$t && \
	  ASAN_OPTIONS=detect_leaks=1 $(FUZZ_BUILD)/fuzz_$$t -max_total_time=$(FUZZ_CLI_SECONDS) \
	  -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 $(FUZZ_BUILD)/corpus_$$t \
	  tests/fuzz/corpus_$$t || exit 1; done

# The same for as long as you like: make fuzz FUZZ_SECONDS=3600 FUZZ_CLI_SECONDS=3600
fuzz: deps
	$(MAKE) test-fuzz

install: build
	cmake --install $(BUILD)

clean:
	rm -rf $(BUILD) $(SAN_BUILD) $(PORTABLE_BUILD) $(ALONE_BUILD) $(FUZZ_BUILD)
