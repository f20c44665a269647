# Builds libcohesive_law.so out of tree against the cached YADE build, with that build's own compile
# flags (its flags.make is Make syntax: CXX_DEFINES, CXX_INCLUDES, CXX_FLAGS), so the ABI matches.
# Called from the top-level Makefile with YADE_BUILD, YADE_LIBDIR and OUT set.
ifndef YADE_BUILD
$(error YADE_BUILD is not set: build from the top-level Makefile ('make plugin'))
endif
include $(YADE_BUILD)/CMakeFiles/pkg_dem.dir/flags.make

OUT ?= ../build/plugin
SOURCES := $(sort $(wildcard *.cpp))
HEADERS := $(wildcard *.hpp *.h)

# One translation unit: YADE's headers are parsed once for all classes.
$(OUT)/libcohesive_law.so: $(OUT)/unity.o
	$(CXX) -shared -fopenmp -o $@.tmp $< -L$(YADE_LIBDIR) -Wl,-rpath,$(YADE_LIBDIR) -lyade -lpkg_dem -lpkg_common
	mv $@.tmp $@

$(OUT)/unity.cpp: $(SOURCES) | $(OUT)
	printf '#include "$(CURDIR)/%s"\n' $(SOURCES) > $@

$(OUT)/unity.o: $(OUT)/unity.cpp $(SOURCES) $(HEADERS)
	$(CXX) $(CXX_DEFINES) $(CXX_INCLUDES) -I$(CURDIR) $(CXX_FLAGS) -Wno-cpp -c $< -o $@

$(OUT):
	mkdir -p $@

.PHONY: clean
clean:
	rm -rf $(OUT)
