# tests/fuzz/Makefile.inc -- bounded libFuzzer run of the grid loader.
# Included by `make fuzz` (make -f Makefile -f tests/fuzz/Makefile.inc).
#
#   make fuzz FUZZ_SECONDS=60
#
# Builds build-fuzz/fuzz_grid_load with clang (libFuzzer + ASan + UBSan) from
# the library sources, copies the seed corpus tests/fuzz/corpus (written by
# tests/fuzz/make_corpus.py) into build-fuzz/corpus, which the fuzzer grows,
# and fuzzes for FUZZ_SECONDS.  Crashing inputs land in build-fuzz/ as
# crash-* / leak-* / timeout-*; add them to tests/fuzz/corpus (and to its
# MANIFEST with the expected status) once fixed.

FUZZ_CC      ?= clang
FUZZ_BUILD   ?= build-fuzz
FUZZ_MAX_LEN ?= 4096
FUZZ_CFLAGS  ?= -g -O1 -fsanitize=fuzzer,address,undefined \
                -fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZ_SRCS    := $(filter-out $(OPT_SRCS),$(sort $(wildcard src/*.c)))

.PHONY: fuzz-build fuzz-run fuzz-run-aircraft fuzz-run-netcdf

$(FUZZ_BUILD)/fuzz_grid_load: tests/fuzz/fuzz_grid_load.c $(FUZZ_SRCS) \
                              $(wildcard src/*.h) include/windshear.h
	@mkdir -p $(FUZZ_BUILD)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -std=c99 -ffp-contract=off -Iinclude -Isrc \
	    tests/fuzz/fuzz_grid_load.c $(FUZZ_SRCS) -o $@ -lm

# The aircraft-file parser (ws_aircraft_parse), seeded with data/aircraft/.
$(FUZZ_BUILD)/fuzz_aircraft_parse: tests/fuzz/fuzz_aircraft_parse.c $(FUZZ_SRCS) \
                                   $(wildcard src/*.h) include/windshear.h
	@mkdir -p $(FUZZ_BUILD)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -std=c99 -ffp-contract=off -Iinclude -Isrc \
	    tests/fuzz/fuzz_aircraft_parse.c $(FUZZ_SRCS) -o $@ -lm

# The classic NetCDF header reader of the importer's length check: includes
# src/ws_netcdf.c, so it needs NetCDF-C and replaces the stub.
FUZZ_NC_SRCS := $(filter-out src/ws_netcdf_stub.c,$(FUZZ_SRCS))
$(FUZZ_BUILD)/fuzz_netcdf_classic: tests/fuzz/fuzz_netcdf_classic.c \
                                   $(FUZZ_SRCS) src/ws_netcdf.c \
                                   $(wildcard src/*.h) include/windshear.h
	@mkdir -p $(FUZZ_BUILD)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -std=c99 -ffp-contract=off -Iinclude -Isrc \
	    -DWS_HAVE_NETCDF=1 $$(pkg-config --cflags netcdf) \
	    tests/fuzz/fuzz_netcdf_classic.c $(FUZZ_NC_SRCS) -o $@ \
	    $$(pkg-config --libs netcdf) -lm

fuzz-build: $(FUZZ_BUILD)/fuzz_grid_load $(FUZZ_BUILD)/fuzz_aircraft_parse

fuzz-run: $(FUZZ_BUILD)/fuzz_grid_load
	@mkdir -p $(FUZZ_BUILD)/corpus
	cp tests/fuzz/corpus/*.wsg $(FUZZ_BUILD)/corpus/
	./$(FUZZ_BUILD)/fuzz_grid_load -max_total_time=$(FUZZ_SECONDS) \
	    -max_len=$(FUZZ_MAX_LEN) -timeout=10 -rss_limit_mb=2048 \
	    -artifact_prefix=$(FUZZ_BUILD)/ -print_final_stats=1 \
	    $(FUZZ_BUILD)/corpus
	$(MAKE) --no-print-directory -f Makefile -f tests/fuzz/Makefile.inc \
	    fuzz-run-aircraft FUZZ_SECONDS=$(FUZZ_SECONDS)
	@if pkg-config --exists netcdf && command -v ncgen >/dev/null; then \
	  $(MAKE) --no-print-directory -f Makefile -f tests/fuzz/Makefile.inc \
	    fuzz-run-netcdf FUZZ_SECONDS=$(FUZZ_SECONDS); \
	else echo "no NetCDF-C or ncgen: skipping fuzz-run-netcdf"; fi

# Half the grid loader's time: the parser is smaller.
fuzz-run-aircraft: $(FUZZ_BUILD)/fuzz_aircraft_parse
	@mkdir -p $(FUZZ_BUILD)/corpus-aircraft
	cp data/aircraft/*.txt $(FUZZ_BUILD)/corpus-aircraft/
	./$(FUZZ_BUILD)/fuzz_aircraft_parse -max_total_time=$$(( ($(FUZZ_SECONDS) + 1) / 2 )) \
	    -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
	    -artifact_prefix=$(FUZZ_BUILD)/aircraft- -print_final_stats=1 \
	    $(FUZZ_BUILD)/corpus-aircraft

# Half the grid loader's time too, seeded with the fixture in the three
# classic formats.
fuzz-run-netcdf: $(FUZZ_BUILD)/fuzz_netcdf_classic
	@mkdir -p $(FUZZ_BUILD)/corpus-netcdf
	for k in classic 64-bit-offset cdf5; do \
	  ncgen -k $$k -o $(FUZZ_BUILD)/corpus-netcdf/pydda_$$k.nc \
	      tests/data/pydda_like.cdl || exit 1; \
	done
	./$(FUZZ_BUILD)/fuzz_netcdf_classic -max_total_time=$$(( ($(FUZZ_SECONDS) + 1) / 2 )) \
	    -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
	    -artifact_prefix=$(FUZZ_BUILD)/netcdf- -print_final_stats=1 \
	    $(FUZZ_BUILD)/corpus-netcdf
