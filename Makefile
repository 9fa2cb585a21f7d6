# plyform - Abaqus-style user subroutines for composite forming, and their hosts.
#   make            library (build/libplyform.{a,so}, single precision libplyform_sp.*),
#                   the recording shims (libplyform_record{,_sp}.so) and the CLI build/plyform
#   make test       build and run every test (SAN=1: AddressSanitizer + UBSan build;
#                   TSAN=1: ThreadSanitizer, clang)
#   make fuzz       libFuzzer on every reader and entry point (FUZZ_SECONDS=60 each)
#   make test-faults  every command's small case with its Nth allocation, then its
#                   Nth write, failing (SAN=1: leaks too; docs/reliability.md)
#   make test-calculix  plyform's umat_ inside CalculiX vs plyform's implicit host
#   make demo       the main job on bundled data
#   make bench      benchmarks (figures in docs/bench.md)
#   make docs       docs/models.md from the law registry, the keyword reference of
#                   docs/case-files.md from the case-file schemas (committed)
#   make man        man/plyform.1 from the commands' option tables (committed)
#   make install PREFIX=/usr/local
#   V=1             show the full compiler commands (one line per target otherwise)
# Missing Debian packages are installed with apt-get when run as root.

SAN ?= 0
FUZZ ?= 0
ifeq ($(FUZZ),1)
# Coverage-guided fuzzing (make fuzz): everything instrumented, clang only.
BUILD ?= build/fuzz
CC := clang
SANFLAGS := -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer \
            -fno-sanitize-recover=all
else ifeq ($(TSAN),1)
# ThreadSanitizer over the threaded hosts (make test TSAN=1).
BUILD ?= build/tsan
CC := clang
SANFLAGS := -fsanitize=thread -fno-omit-frame-pointer
else ifeq ($(SAN),1)
BUILD ?= build/san
SANFLAGS := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
else
BUILD ?= build
SANFLAGS :=
endif
PREFIX ?= /usr/local

V ?= 0
ifeq ($(V),1)
Q :=
say = @:
else
Q := @
say = @printf '  %-6s %s\n' '$(1)' '$(2)'
endif

CC ?= cc
FC := gfortran
WARN := -Wall -Wextra -Werror
# No -ffast-math, and one contraction policy everywhere: results must not
# depend on nblock, remainder loops or threads (docs/design.md).
# assert() checks preconditions in the sanitizer builds only: a release
# build (and the Abaqus objects) must report, never abort.
OPT := -O2 -g -ffp-contract=off $(if $(filter 1,$(SAN) $(TSAN) $(FUZZ)),,-DNDEBUG)
# Every include names its path from the top folder ("core/tensor.h"), so the
# layer of a header is visible where it is included.
CFLAGS_LIB := -std=c11 $(OPT) -fPIC $(WARN) -I. -Iinclude $(SANFLAGS)
CFLAGS_HOST := $(CFLAGS_LIB) -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE \
               -DPF_BUILD_DIR=\"$(BUILD)\"
# The membrane chunk kernels take sqrt in vector lanes: gcc keeps a sqrt
# that may set errno (which no kernel reads) a scalar call.  Not fast-math:
# sqrt is correctly rounded either way, the same bits.
$(BUILD)/obj/laws/membrane/%.o $(BUILD)/obj_sp/laws/membrane/%.o: CFLAGS_LIB += -fno-math-errno
# gfortran's sanitizer runtimes are gcc's: with clang (TSAN=1, CC=clang
# SAN=1) the Fortran fixtures (users' libraries, which need no
# instrumentation) are built plain, so only clang's runtime is loaded.
FSANFLAGS := $(if $(findstring clang,$(CC)),,$(SANFLAGS))
FFLAGS := -O2 -g -fPIC -ffp-contract=off -Wall -Werror -Wno-unused-dummy-argument \
          -Wno-unused-variable -Wno-conversion $(FSANFLAGS)
# A Fortran program calling the instrumented library links with the C
# compiler's sanitizer runtime (clang's is not gfortran's).
FLD := $(if $(findstring clang,$(CC)),$(CC) $(SANFLAGS),$(FC) $(FFLAGS))
FLD_LIBS := $(if $(findstring clang,$(CC)),-lgfortran,)
HOST_LIBS := -lgsl -lgslcblas -lsundials_cvode -lsundials_nvecserial -ldl -lpthread -lm

# Layers, bottom up (docs/design.md; scripts/check_layers.sh keeps them):
# core -> laws -> the Abaqus entry points -> driver/{io,hosts,cases,rigs}
# -> calib (-> calib/selftest) -> cli.  The first three are the library a
# solver links; the rest is the host side.
LIB_DIRS := core laws laws/membrane laws/bending laws/interface umat vumat vugens vuinteraction
LIB_SRC := $(wildcard $(addsuffix /*.c,$(LIB_DIRS)))
HOST_SRC := $(wildcard driver/io/*.c driver/hosts/*.c driver/cases/*.c driver/rigs/*.c calib/*.c)
# The recorder (docs/record.md): in the host, and with the shim that defines
# the Abaqus symbols in libplyform_record.so (never in an archive of the host).
REC_SRC := $(filter-out record/shim.c,$(wildcard record/*.c))
SELFTEST_SRC := $(wildcard calib/selftest/*.c)
CLI_SRC := $(wildcard cli/*.c)
TEST_SRC := $(wildcard tests/test_*.c)
TEST_SUPPORT_SRC := $(wildcard tests/support/*.c)
FUZZ_SRC := $(wildcard tests/fuzz/fuzz_*.c)

LIB_OBJ := $(LIB_SRC:%.c=$(BUILD)/obj/%.o)
LIB_SP_OBJ := $(LIB_SRC:%.c=$(BUILD)/obj_sp/%.o)
HOST_OBJ := $(HOST_SRC:%.c=$(BUILD)/obj/%.o)
REC_OBJ := $(REC_SRC:%.c=$(BUILD)/obj/%.o)
SELFTEST_OBJ := $(SELFTEST_SRC:%.c=$(BUILD)/obj/%.o)
CLI_OBJ := $(CLI_SRC:%.c=$(BUILD)/obj/%.o)
TEST_SUPPORT_OBJ := $(TEST_SUPPORT_SRC:%.c=$(BUILD)/obj/%.o)
TEST_BIN := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
FUZZ_REPLAY := $(FUZZ_SRC:tests/fuzz/%.c=$(BUILD)/tests/replay_%)
FUZZ_BIN := $(FUZZ_SRC:tests/fuzz/%.c=$(BUILD)/fuzzers/%)

LIBS := $(BUILD)/libplyform.a $(BUILD)/libplyform.so $(BUILD)/libplyform_sp.a \
        $(BUILD)/libplyform_sp.so $(BUILD)/plyform_abaqus.o $(BUILD)/plyform_abaqus_sp.o \
        $(BUILD)/libplyform_record.so $(BUILD)/libplyform_record_sp.so
HOST_ARS := $(BUILD)/libplyform_selftest.a $(BUILD)/libplyform_host.a $(BUILD)/libplyform.a
# Fortran callers of plyform's entries (call_*.f; the Explicit ones also in
# single precision, *_sp) and Fortran spies of the prototypes (spy_*.f).
FORTRAN_CALLERS := call_vumat call_umat call_ugens call_vugens call_vuinter call_vfriction
FORTRAN_CALLERS_SP := call_vumat_sp call_vugens_sp call_vuinter_sp call_vfriction_sp
FORTRAN_SPIES := libspy_umat.so libspy_ugens.so libspy_vugens.so libspy_vuinter.so \
                 libspy_vfriction.so
FORTRAN_TEST := $(addprefix $(BUILD)/fortran/,libfvumat_iso.so $(FORTRAN_CALLERS) \
                  $(FORTRAN_CALLERS_SP) $(FORTRAN_SPIES))

.PHONY: all deps test test-threads test-faults check-layers test-calculix demo bench fuzz fuzz-run install clean
.SECONDARY:
all: deps $(LIBS) $(BUILD)/plyform

# clang builds (make fuzz, CC=clang SAN=1, TSAN=1) also need clang's runtime.
deps:
	@scripts/deps.sh $(if $(findstring clang,$(CC)),clang libclang-rt-14-dev)

# Order-only on deps: with -j, nothing compiles before the packages are in.
$(BUILD)/obj/%.o: %.c | deps
	@mkdir -p $(dir $@)
	$(call say,CC,$<)
	$(Q)$(CC) $(if $(filter $(LIB_SRC),$<),$(CFLAGS_LIB),$(CFLAGS_HOST)) -MMD -MP -c $< -o $@

$(BUILD)/obj_sp/%.o: %.c | deps
	@mkdir -p $(dir $@)
	$(call say,CC-SP,$<)
	$(Q)$(CC) $(if $(filter $(LIB_SRC),$<),$(CFLAGS_LIB),$(CFLAGS_HOST)) -DPF_SINGLE -MMD -MP \
	    -c $< -o $@

# Objects go in by path: two layers may hold files of the same name.
$(BUILD)/%.a:
	$(call say,AR,$@)
	$(Q)rm -f $@ && ar rcsP $@ $^
$(BUILD)/libplyform.a: $(LIB_OBJ)
$(BUILD)/libplyform_sp.a: $(LIB_SP_OBJ)
$(BUILD)/libplyform_host.a: $(HOST_OBJ) $(REC_OBJ)
$(BUILD)/libplyform_selftest.a: $(SELFTEST_OBJ)
# The message routines (xplb_abqerr_, stdb_abqerr_) stay undefined: the
# solver, or the plyform host, provides them.  -Bsymbolic: the library's own
# calls between its functions bind inside it, so a host that exports a
# function of the same name (the double-precision twin, in a host that loads
# libplyform_sp) cannot capture them.
$(BUILD)/libplyform.so: $(LIB_OBJ)
	$(call say,LD,$@)
	$(Q)$(CC) -shared -Wl,-Bsymbolic $(SANFLAGS) -o $@ $^ -lm
$(BUILD)/libplyform_sp.so: $(LIB_SP_OBJ)
	$(call say,LD,$@)
	$(Q)$(CC) -shared -Wl,-Bsymbolic $(SANFLAGS) -o $@ $^ -lm
# The recording shim a user links in place of their vumat_/umat_ (record/shim.c).
$(BUILD)/libplyform_record.so: $(REC_OBJ) $(BUILD)/obj/record/shim.o
	$(call say,LD,$@)
	$(Q)$(CC) -shared -Wl,-Bsymbolic $(SANFLAGS) -o $@ $^ -ldl -lpthread -lm
# The same for a single-precision Abaqus/Explicit build (records of 4-byte reals).
$(BUILD)/libplyform_record_sp.so: $(REC_SRC:%.c=$(BUILD)/obj_sp/%.o) $(BUILD)/obj_sp/record/shim.o
	$(call say,LD,$@)
	$(Q)$(CC) -shared -Wl,-Bsymbolic $(SANFLAGS) -o $@ $^ -ldl -lpthread -lm
# One relocatable object with every entry point, for `abaqus job=... user=`.
$(BUILD)/plyform_abaqus.o: $(LIB_OBJ)
	$(call say,LD,$@)
	$(Q)ld -r -o $@ $^
$(BUILD)/plyform_abaqus_sp.o: $(LIB_SP_OBJ)
	$(call say,LD,$@)
	$(Q)ld -r -o $@ $^

# -rdynamic: libraries loaded with --lib resolve xplb_abqerr_ against the host.
$(BUILD)/plyform: $(CLI_OBJ) $(HOST_ARS)
	$(call say,LD,$@)
	$(Q)$(CC) $(SANFLAGS) -rdynamic -o $@ -Wl,--start-group $^ -Wl,--end-group $(HOST_LIBS)

# The test support as an archive: a test links only the support files it
# calls, so a test program holds no more of the library than it means to
# (test_abi_fortran_single must not contain the double contact adapters
# that the forming support's rig calls pull in).
$(BUILD)/tests/libsupport.a: $(TEST_SUPPORT_OBJ)
	@mkdir -p $(dir $@)
	$(call say,AR,$@)
	$(Q)rm -f $@ && $(AR) rcs $@ $^
# Order-only plyform: many tests run the command, so a test built alone still runs.
$(BUILD)/tests/%: $(BUILD)/obj/tests/%.o $(BUILD)/tests/libsupport.a $(HOST_ARS) | $(BUILD)/plyform
	@mkdir -p $(dir $@)
	$(call say,LD,$@)
	$(Q)$(CC) $(SANFLAGS) -rdynamic -o $@ -Wl,--start-group $^ -Wl,--end-group -lcmocka $(HOST_LIBS)
# test_options walks the commands' option tables: the CLI but its main().
$(BUILD)/tests/test_options: $(filter-out $(BUILD)/obj/cli/main.o,$(CLI_OBJ))
# test_cli runs a Fortran VUMAT through --lib: built with it, so the test runs on its own.
$(BUILD)/tests/test_cli: | $(BUILD)/fortran/libfvumat_iso.so

# Fortran ABI fixtures: a user VUMAT compiled against the shipped
# vaba_param.inc, Fortran programs calling plyform's C entries (double, and
# single precision against fortran/single with libplyform_sp), and spies.
$(BUILD)/fortran/libfvumat_iso.so: tests/fortran/vumat_iso.f fortran/double/vaba_param.inc
	@mkdir -p $(dir $@)
	$(call say,FC,$<)
	$(Q)$(FC) $(FFLAGS) -Ifortran/double -shared -o $@ $<
$(BUILD)/fortran/call_%: tests/fortran/call_%.f tests/fortran/abqerr.f \
                         $(wildcard fortran/double/*.inc) $(BUILD)/libplyform.a
	@mkdir -p $(dir $@)
	$(call say,FC,$<)
	$(Q)$(FC) $(FFLAGS) -Ifortran/double -c -o $@.o $<
	$(Q)$(FC) $(FFLAGS) -Ifortran/double -c -o $@.abqerr.o tests/fortran/abqerr.f
	$(Q)$(FLD) -o $@ $@.o $@.abqerr.o $(BUILD)/libplyform.a $(FLD_LIBS) -lm
$(BUILD)/fortran/call_%_sp: tests/fortran/call_%.f tests/fortran/abqerr.f \
                            $(wildcard fortran/single/*.inc) $(BUILD)/libplyform_sp.a
	@mkdir -p $(dir $@)
	$(call say,FC-SP,$<)
	$(Q)$(FC) $(FFLAGS) -Ifortran/single -c -o $@.o $<
	$(Q)$(FC) $(FFLAGS) -Ifortran/single -c -o $@.abqerr.o tests/fortran/abqerr.f
	$(Q)$(FLD) -o $@ $@.o $@.abqerr.o $(BUILD)/libplyform_sp.a $(FLD_LIBS) -lm
$(BUILD)/fortran/libspy_%.so: tests/fortran/spy_%.f tests/fortran/spy_rec.f \
                              $(wildcard fortran/double/*.inc)
	@mkdir -p $(dir $@)
	$(call say,FC,$<)
	$(Q)$(FC) $(FFLAGS) -Ifortran/double -shared -o $@ $< tests/fortran/spy_rec.f

# tests/test_record.c: a changed library (plyform's vumat_, vugens_ and
# vuinteraction_, renamed, one output each perturbed) to replay against, and
# the recording shim.
$(BUILD)/tests/libvumat_perturbed.so: tests/record/vumat_perturbed.c $(BUILD)/plyform_abaqus.o
	@mkdir -p $(dir $@)
	$(call say,LD,$@)
	$(Q)objcopy --redefine-sym vumat_=pf_plyform_vumat_ --redefine-sym vugens_=pf_plyform_vugens_ \
	    --redefine-sym vuinteraction_=pf_plyform_vuinteraction_ $(BUILD)/plyform_abaqus.o $@.o
	$(Q)$(CC) $(CFLAGS_LIB) -shared -Wl,-Bsymbolic -o $@ $< $@.o -lm
$(BUILD)/tests/test_record: | $(BUILD)/tests/libvumat_perturbed.so $(BUILD)/libplyform_record.so \
                              $(BUILD)/plyform $(BUILD)/libplyform.so \
                              $(BUILD)/libplyform_record_sp.so $(BUILD)/libplyform_sp.so

# The fuzz harnesses: replayed over their corpora by make test (any
# compiler), fuzzed by make fuzz (clang, libFuzzer) for FUZZ_SECONDS each.
$(BUILD)/tests/replay_%: $(BUILD)/obj/tests/fuzz/%.o $(BUILD)/obj/tests/fuzz/fuzz.o \
                         $(BUILD)/obj/tests/fuzz/standalone.o $(HOST_ARS)
	@mkdir -p $(dir $@)
	$(call say,LD,$@)
	$(Q)$(CC) $(SANFLAGS) -rdynamic -o $@ -Wl,--start-group $^ -Wl,--end-group $(HOST_LIBS)
$(BUILD)/fuzzers/%: $(BUILD)/obj/tests/fuzz/%.o $(BUILD)/obj/tests/fuzz/fuzz.o $(HOST_ARS)
	@mkdir -p $(dir $@)
	$(call say,LD,$@)
	$(Q)$(CC) $(SANFLAGS) -fsanitize=fuzzer -rdynamic -o $@ -Wl,--start-group $^ \
	    -Wl,--end-group $(HOST_LIBS)

FUZZ_SECONDS ?= 60
fuzz:
	@$(MAKE) --no-print-directory FUZZ=1 fuzz-run
fuzz-run: deps $(FUZZ_BIN)
	@scripts/fuzz.sh fuzz $(BUILD) $(FUZZ_SECONDS)

# The tests that run threads (the explicit point host, the forming host, the
# CLI with THREADS=): under ThreadSanitizer with make test-threads TSAN=1.
THREAD_TESTS := $(filter $(addprefix $(BUILD)/tests/,test_blocks test_cli test_form_verify \
                                                   test_form_threads), $(TEST_BIN))
test-threads: all $(THREAD_TESTS) $(BUILD)/fortran/libfvumat_iso.so
	@scripts/run_tests.sh $(BUILD) $(THREAD_TESTS)

# Fault injection (docs/reliability.md): the CLI linked with every allocation
# and write call of plyform's code wrapped (tests/faults/inject.c), so that
# the Nth one fails; tests/faults/sweep.sh runs the small cases of every
# command over N.  With SAN=1 a leak on a failure path fails it too.
FAULT_WRAP := malloc calloc realloc strdup strndup getline fopen fdopen fmemopen popen \
              opendir newlocale gsl_vector_alloc gsl_matrix_alloc gsl_permutation_alloc \
              gsl_multimin_fminimizer_alloc gsl_multifit_nlinear_alloc \
              gsl_integration_fixed_alloc fwrite fputs fputc putchar puts vfprintf fprintf \
              printf fflush fclose fsync rename mkstemp mkdtemp mkdir pthread_create dlopen
comma := ,
$(BUILD)/plyform-faults: $(CLI_OBJ) $(BUILD)/obj/tests/faults/inject.o $(HOST_ARS)
	$(call say,LD,$@)
	$(Q)$(CC) $(SANFLAGS) -rdynamic -o $@ $(addprefix -Wl$(comma)--wrap=,$(FAULT_WRAP)) \
	    -Wl,--start-group $^ -Wl,--end-group $(HOST_LIBS)
test-faults: all $(BUILD)/plyform-faults
	@tests/faults/sweep.sh $(BUILD)

check-layers:
	@scripts/check_layers.sh

# docs/models.md is printed from the law registry (laws/registry.c):
# committed, and tests/test_registry.c fails when it is stale.
.PHONY: docs
docs: $(BUILD)/plyform
	$(call say,GEN,docs/models.md)
	$(Q)$(BUILD)/plyform props --markdown > docs/models.md.tmp && \
	    mv docs/models.md.tmp docs/models.md
	$(call say,GEN,docs/case-files.md)
	$(Q)scripts/gen_case_files.sh $(BUILD)/plyform

# PF_TEST_SANITIZED: in the sanitizer build the gap self-tests run one twin
# per scenario (every code path, a sixth of the time); their rates are
# asserted at full counts in the normal build (tests/test_gap.c).
test: all check-layers $(TEST_BIN) $(FORTRAN_TEST) $(FUZZ_REPLAY)
	@PF_TEST_SANITIZED=$(SAN) scripts/run_tests.sh $(BUILD) $(TEST_BIN)
	@scripts/fuzz.sh replay $(BUILD)
	@scripts/check_readme.sh $(BUILD)
	@$(BUILD)/plyform check fixtures/verification
	@scripts/check_links.sh

# CalculiX as a real host of plyform's umat_ (docs/calculix.md): builds ccx
# once from Debian's calculix-ccx source into /var/cache/plyform (root) or
# $HOME/.cache/plyform, links libplyform.a in place of ccx's example umat, runs
# single-element jobs and compares them with plyform's implicit host.
test-calculix: all
	@CCX_LDFLAGS="$(SANFLAGS)" tests/calculix/run.sh $(BUILD)

demo: all
	@scripts/demo.sh $(BUILD)

# The UD-tape hemisphere study (docs/forming.md, UD stacks): long (tens of
# minutes on two cores), so not part of make test.  N, STROKE, DT, JOBS, LAWS
# from the environment (scripts/study_ud_hemisphere.sh).
.PHONY: study-ud-hemisphere
study-ud-hemisphere: all
	@scripts/study_ud_hemisphere.sh $(BUILD) $(BUILD)/study-ud-hemisphere

# The woven-hemisphere study's variations (docs/forming.md, the study's
# variations): the 50 x 50 fixture, segmented holders, the yarns at 45 deg,
# shells, a user's VUMAT; long (the 50 x 50 run alone 15 min of CPU or more),
# so not part of make test.  JOBS, RUNS from the environment
# (scripts/study_hemisphere.sh).
.PHONY: study-hemisphere
study-hemisphere: all
	@scripts/study_hemisphere.sh $(BUILD) $(BUILD)/study-hemisphere

# The plate-buckling mesh study (docs/forming.md, Plate buckling): the test's
# meshes and a 16 x 16 quarter, overlaid and as shells alone, some 32 s of CPU.
.PHONY: study-buckle
study-buckle: $(BUILD)/tests/test_form_buckle
	@PF_BUCKLE_STUDY=1 $(BUILD)/tests/test_form_buckle

# The gap self-tests' interval coverage at 60 twins a scenario, the readings
# 120 (docs/gap.md, Measured guarantees), each family's coverage placed by
# its exact (Clopper-Pearson) 95 % interval against the 90-98 % band: inside,
# cannot place, or outside (scripts/clopper_pearson.py); minutes of CPU, so
# not in make test.
.PHONY: coverage-gap
coverage-gap: all
	@scripts/gap_coverage.sh $(BUILD) $(BUILD)/coverage-gap

# BENCH_JSON=FILE: the membrane laws' figures in FILE, the section laws' in
# FILE.vugens.json, PF_FRIC's in FILE.vuinter.json.
bench: all $(BUILD)/tests/bench_vumat $(BUILD)/tests/bench_vugens $(BUILD)/tests/bench_vuinter \
       $(BUILD)/tests/bench_form
	@$(BUILD)/tests/bench_vumat $(BENCH_JSON)
	@$(BUILD)/tests/bench_vugens $(if $(BENCH_JSON),$(BENCH_JSON).vugens.json)
	@$(BUILD)/tests/bench_vuinter $(if $(BENCH_JSON),$(BENCH_JSON).vuinter.json)
	@$(BUILD)/tests/bench_form

# The manual page, from the commands' option tables (cli/cmd_*.c) as their
# --help is: committed, and tests/test_options.c fails when it is stale.
.PHONY: man
man: $(BUILD)/plyform
	$(call say,GEN,man/plyform.1)
	$(Q)$(BUILD)/plyform help man > man/plyform.1.tmp && mv man/plyform.1.tmp man/plyform.1

install: all
	install -d $(PREFIX)/lib $(PREFIX)/include/plyform $(PREFIX)/bin \
	    $(PREFIX)/share/plyform/fortran/double $(PREFIX)/share/plyform/fortran/single \
	    $(PREFIX)/lib/pkgconfig
	install -m 644 $(BUILD)/libplyform.a $(BUILD)/libplyform_sp.a $(PREFIX)/lib
	install -m 644 $(BUILD)/plyform_abaqus.o $(BUILD)/plyform_abaqus_sp.o $(PREFIX)/lib
	install -m 755 $(BUILD)/libplyform.so $(BUILD)/libplyform_sp.so $(PREFIX)/lib
	install -m 755 $(BUILD)/libplyform_record.so $(BUILD)/libplyform_record_sp.so $(PREFIX)/lib
	install -m 644 include/plyform/*.h $(PREFIX)/include/plyform
	install -m 755 $(BUILD)/plyform $(PREFIX)/bin
	install -m 644 fortran/double/*.inc $(PREFIX)/share/plyform/fortran/double
	install -m 644 fortran/single/*.inc $(PREFIX)/share/plyform/fortran/single
	sed -e 's|@PREFIX@|$(PREFIX)|' scripts/plyform.pc.in > $(PREFIX)/lib/pkgconfig/plyform.pc
	install -d $(PREFIX)/share/man/man1
	install -m 644 man/plyform.1 $(PREFIX)/share/man/man1

clean:
	rm -rf build

-include $(LIB_OBJ:.o=.d) $(LIB_SP_OBJ:.o=.d) $(HOST_OBJ:.o=.d) $(SELFTEST_OBJ:.o=.d)
-include $(REC_OBJ:.o=.d) $(BUILD)/obj/record/shim.d $(REC_SRC:%.c=$(BUILD)/obj_sp/%.d)
-include $(BUILD)/obj_sp/record/shim.d
-include $(CLI_OBJ:.o=.d) $(TEST_SUPPORT_OBJ:.o=.d) $(TEST_SRC:tests/%.c=$(BUILD)/obj/tests/%.d)
-include $(wildcard $(BUILD)/obj/tests/fuzz/*.d)
