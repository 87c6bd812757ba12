# The README's two commands:
#   make demo   build, then show what glint does
#   make test   build with -Werror and run every test; then the same under
#               AddressSanitizer + UBSan; then the portable-only build; then
#               the fuzz targets (the formula parser for a minute, the
#               option and scene value parsers for 25 s each)
# Both install missing system packages first (scripts/deps.sh).
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
BUILD ?= build
SAN_BUILD ?= build-sanitize
PORTABLE_BUILD ?= build-portable
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_CLI_SECONDS ?= 25
CMAKE_FLAGS ?=

.PHONY: all deps build demo bench test test-release test-sanitize test-portable test-fuzz fuzz install clean

all: build

deps:
	@scripts/deps.sh

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@scripts/demo.sh $(BUILD)/glint

# Speed against the peers (about a minute; 'glint bench --quick' for seconds).
bench: build
	$(BUILD)/glint bench
	$(BUILD)/bench_render_frame

test: deps
	$(MAKE) test-release test-sanitize test-portable test-fuzz

test-release:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DGLINT_WERROR=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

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
fuzz: deps test-fuzz

install: build
	cmake --install $(BUILD)

clean:
	rm -rf $(BUILD) $(SAN_BUILD) $(PORTABLE_BUILD) $(FUZZ_BUILD)
