# The README's commands:
#   make demo    build, then show what glint does
#   make check   the quick tier: the -Werror build and every test but the
#                exhaustive ULP sweeps (those run sampled); about 2 minutes
#   make test    build with -Werror and run every test (the explorer's browser
#                test among them); the library alone
#                (GLINT_TOOLS=OFF, no tool package to be found); then the same
#                under AddressSanitizer + UBSan; then the portable-only build
#                (also the one without glint gpu's compiler);
#                then the AArch64 build (the NEON level) under qemu-aarch64;
#                then each fuzz target for 10 s, two at a time
#   make test-aarch64  that AArch64 step alone (about 70 s on two cores)
# demo and test install missing system packages first (scripts/deps.sh);
# make, make build and make check never do.
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
BUILD ?= build
SAN_BUILD ?= build-sanitize
PORTABLE_BUILD ?= build-portable
ALONE_BUILD ?= build-alone
AARCH64_BUILD ?= build-aarch64
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 10
CMAKE_FLAGS ?=

.PHONY: all deps build demo bench check test test-release test-alone test-sanitize test-portable test-aarch64 test-fuzz fuzz install clean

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
	$(BUILD)/bench_png_encode

# The quick tier: everything but the exhaustive sweeps (label sweep; their
# sampled twins, label sampled, run instead) and the sanitizer pass.
check:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DGLINT_WERROR=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) -LE sweep

test: deps
	$(MAKE) test-release test-alone test-sanitize test-portable test-aarch64 test-fuzz

# The sweeps' sampled twins (label sampled) are left to make check: the
# sweeps themselves run here.
test-release:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DGLINT_WERROR=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) -LE sampled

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
# 127th float). The explorer's page (WebAssembly, the browser test) is the
# release build's: here, as in the portable and fuzz builds, GLINT_EXPLORER
# is OFF, and the tests check what a glint without it says.
test-sanitize:
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLINT_WERROR=ON -DGLINT_SANITIZE=ON \
	  -DGLINT_EXPLORER=OFF $(CMAKE_FLAGS)
	cmake --build $(SAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=abort_on_error=1:detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(SAN_BUILD) --output-on-failure -j $(JOBS) -LE 'sampled|hardware'

# The build without the x86 kernels (GLINT_SIMD=OFF): the lobe tests. It
# is also the build without the GPU compiler (GLINT_GPU=OFF): glint gpu's
# parts that need no driver, and what glint gpu says without it.
test-portable:
	cmake -S . -B $(PORTABLE_BUILD) -DCMAKE_BUILD_TYPE=Release -DGLINT_WERROR=ON -DGLINT_SIMD=OFF -DGLINT_TEST_STRIDE=251 \
	  -DGLINT_EXPLORER=OFF -DGLINT_GPU=OFF $(CMAKE_FLAGS)
	cmake --build $(PORTABLE_BUILD) -j $(JOBS)
	ctest --test-dir $(PORTABLE_BUILD) --output-on-failure -j $(JOBS) -L 'lobe|gpu'

# The NEON level: the library alone (as test-alone) cross-compiled for
# AArch64 (gcc-aarch64-linux-gnu, cmake/aarch64-linux-gnu.cmake), its tests
# run under qemu-aarch64 through ctest. The lobe tests but the integer
# forms' (test_fixed*, which have no SIMD level): NEON's exact forms against
# the portable level bit for bit, its fast forms within their bounds, the
# domain rules; the sweeps sample every 4093rd float (emulation is slow).
# The last lines say which levels were checked: neon must be among them.
test-aarch64:
	cmake -S . -B $(AARCH64_BUILD) -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu.cmake \
	  -DCMAKE_BUILD_TYPE=Release -DGLINT_WERROR=ON -DGLINT_TOOLS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON \
	  -DGLINT_TEST_STRIDE=4093 $(CMAKE_FLAGS)
	cmake --build $(AARCH64_BUILD) -j $(JOBS)
	ctest --test-dir $(AARCH64_BUILD) --output-on-failure -j $(JOBS) -L lobe -LE sampled -E '^test_fixed'
	@grep -hE '^levels (compared|with fast)|best here' $(AARCH64_BUILD)/Testing/Temporary/LastTest.log | sort -u

# The fuzz targets (clang, libFuzzer, ASan + UBSan), each for FUZZ_SECONDS
# on its committed seeds, FUZZ_JOBS at once (new finds go into
# build-fuzz/corpus/TARGET, a log into build-fuzz/TARGET.log); a crash,
# hang, leak, out-of-memory or sanitizer report fails. A target's seeds are
# tests/fuzz/corpus_NAME for fuzz_NAME unless FUZZ_SEEDS_<target> says
# otherwise. Add a target to FUZZ_TARGETS (and to CMakeLists.txt's
# GLINT_FUZZ section) to run it here.
FUZZ_TARGETS = fuzz_formula fuzz_options fuzz_values fuzz_image \
               fuzz_mesh_obj fuzz_mesh_ply fuzz_mesh_stl fuzz_mesh_off fuzz_mesh_gltf fuzz_mesh_glb
FUZZ_SEEDS_fuzz_formula = tests/fuzz/corpus
FUZZ_JOBS ?= 2
# assimp leaks what it read when a reader throws (tests/fuzz/lsan_mesh.supp)
FUZZ_ENV_fuzz_mesh = LSAN_OPTIONS=suppressions=$(CURDIR)/tests/fuzz/lsan_mesh.supp

test-fuzz:
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLINT_FUZZ=ON -DGLINT_TESTS=OFF \
	  -DGLINT_EXPLORER=OFF $(CMAKE_FLAGS)
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target $(FUZZ_TARGETS)
	$(MAKE) --no-print-directory -j $(FUZZ_JOBS) $(addprefix fuzz-run-,$(FUZZ_TARGETS))

fuzz-run-%:
	@mkdir -p $(FUZZ_BUILD)/corpus/$*
	@echo "fuzzing $* for $(FUZZ_SECONDS) s"
	@ASAN_OPTIONS=detect_leaks=1 $(if $(filter fuzz_mesh_%,$*),$(FUZZ_ENV_fuzz_mesh)) \
	  $(FUZZ_BUILD)/$* -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
	  -artifact_prefix=$(FUZZ_BUILD)/$*- $(FUZZ_BUILD)/corpus/$* \
	  $(or $(FUZZ_SEEDS_$*),tests/fuzz/corpus_$(patsubst fuzz_%,%,$*)) > $(FUZZ_BUILD)/$*.log 2>&1 \
	  || { tail -n 40 $(FUZZ_BUILD)/$*.log; echo "$*: failed (log: $(FUZZ_BUILD)/$*.log)"; exit 1; }
	@echo "$*: $$(grep -h number_of_executed_units $(FUZZ_BUILD)/$*.log | sed 's/.*: *//') runs, no finding"

# The same for as long as you like, e.g. an hour each, or one target:
#   make fuzz FUZZ_SECONDS=3600
#   make fuzz FUZZ_SECONDS=600 FUZZ_TARGETS=fuzz_mesh_ply
fuzz: deps test-fuzz

install: build
	cmake --install $(BUILD)

clean:
	rm -rf $(BUILD) $(SAN_BUILD) $(PORTABLE_BUILD) $(ALONE_BUILD) $(AARCH64_BUILD) $(FUZZ_BUILD)
