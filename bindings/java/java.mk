# bindings/java/java.mk — the Java bindings: SWIG (bindings/java/neatbiped_java.i over the
# language-neutral bindings/swig/neatbiped.i), the JNI library linked with the static library,
# the jar (classes + the JNI library under org/neatbiped/native/<os>-<arch>/) and the JUnit 5 suite.
# Run from the repository root:
#   make -f bindings/java/java.mk java        # $(BUILD)/java/neatbiped.jar
#   make -f bindings/java/java.mk java-test   # the jar, then JUnit 5 (Debian junit5) on it
#   make -f bindings/java/java.mk java-bench  # one controller step through Java (make bench)
#   make -f bindings/java/java.mk java-asan-test  # the suite under ASan + UBSan (library in $(ASAN_BUILD))
BUILD   ?= build
CC      ?= cc
JAVAC   ?= javac
JAVA    ?= java
JAR     ?= jar
JAVA_HOME ?= $(patsubst %/bin/javac,%,$(realpath $(shell command -v $(JAVAC) 2>/dev/null)))
JUNIT   ?= /usr/share/java/junit-platform-console-standalone.jar
JDIR    := $(BUILD)/java
GEN     := $(JDIR)/gen/org/neatbiped
JNI_LIB := $(JDIR)/libneatbiped_jni.so
JARFILE := $(JDIR)/neatbiped.jar
PLATFORM := linux-$(shell uname -m)
JAVA_SRC := $(sort $(wildcard bindings/java/src/main/java/org/neatbiped/*.java))
TEST_SRC := $(sort $(wildcard bindings/java/src/test/java/org/neatbiped/*.java))
SWIG_SRC := bindings/java/neatbiped_java.i $(wildcard bindings/swig/*.i) $(wildcard include/neatbiped/*.h)
# SAN=1: the wrapper built with the sanitizers against $(BUILD)'s SAN=1 library (see java-asan-test)
SAN_FLAGS := -fsanitize=address,undefined -fno-omit-frame-pointer
JSAN := $(if $(filter 1,$(SAN)),$(SAN_FLAGS))
JCFLAGS := -std=c11 -D_POSIX_C_SOURCE=200809L -O2 -g -fPIC -Wall -Wno-unused-function -Wno-discarded-qualifiers \
           -fno-strict-aliasing -ffp-contract=off -Iinclude -I$(JAVA_HOME)/include -I$(JAVA_HOME)/include/linux $(JSAN)
LIBS := $(BUILD)/lib/libneatbiped.a $(shell pkg-config --libs bullet-float64 libcjson) -lstdc++ -lm -pthread
NBREF_SAN := $(JSAN)

.PHONY: java java-test java-lib java-bench java-install java-asan-test
include tests/bindings/nbref.mk

java-lib:
	@$(MAKE) --no-print-directory -f Makefile BUILD=$(BUILD) $(if $(SAN),SAN=$(SAN)) lib programs

$(JDIR)/neatbiped_wrap.c: $(SWIG_SRC)
	@rm -rf $(JDIR)/gen && mkdir -p $(GEN)
	swig -java -package org.neatbiped -outdir $(GEN) -Ibindings/swig -Iinclude -o $@ bindings/java/neatbiped_java.i

$(JNI_LIB): $(JDIR)/neatbiped_wrap.c $(BUILD)/lib/libneatbiped.a
	$(CC) $(JCFLAGS) -c $< -o $(JDIR)/neatbiped_wrap.o
	$(CC) -shared $(JSAN) -o $@ $(JDIR)/neatbiped_wrap.o $(LIBS) -Wl,--no-undefined

$(JARFILE): $(JNI_LIB) $(JAVA_SRC)
	rm -rf $(JDIR)/classes && mkdir -p $(JDIR)/classes/org/neatbiped/native/$(PLATFORM)
	$(JAVAC) --release 17 -Xlint:all,-serial -d $(JDIR)/classes $(GEN)/*.java $(JAVA_SRC)
	cp $(JNI_LIB) $(JDIR)/classes/org/neatbiped/native/$(PLATFORM)/
	$(JAR) --create --file $@ -C $(JDIR)/classes .

java: java-lib
	@$(MAKE) --no-print-directory -f bindings/java/java.mk BUILD=$(BUILD) $(JARFILE)

$(JDIR)/test-classes/.stamp: $(JARFILE) $(TEST_SRC) $(wildcard examples/java/*.java)
	rm -rf $(JDIR)/test-classes && mkdir -p $(JDIR)/test-classes
	$(JAVAC) --release 17 -Xlint:all -d $(JDIR)/test-classes -cp $(JARFILE):$(JUNIT) $(TEST_SRC) examples/java/*.java
	touch $@

# The suite loads the JNI library the way a user's program does: from the jar (no java.library.path).
JAVA_TEST_ENV = NB_ROOT=$(abspath .) NB_BUILD=$(abspath $(BUILD)) NB_REF=$(abspath $(NBREF))
java-test: java-lib
	@$(MAKE) --no-print-directory -f bindings/java/java.mk BUILD=$(BUILD) $(JARFILE) $(JDIR)/test-classes/.stamp $(NBREF)
	$(JAVA_TEST_ENV) $(JAVA_PRELOAD) $(JAVA) $(JAVA_OPTS) -Xmx256m -jar $(JUNIT) --disable-banner --disable-ansi-colors --details=tree --fail-if-no-tests \
	  --class-path $(JARFILE):$(JDIR)/test-classes --select-package org.neatbiped
	@echo "java-test: the loader from java.library.path:"
	$(JAVA_TEST_ENV) $(JAVA_PRELOAD) $(JAVA) -Djava.library.path=$(JDIR) -cp $(JARFILE):$(JDIR)/test-classes org.neatbiped.LoaderCheck java.library.path

java-bench: java-lib
	@$(MAKE) --no-print-directory -f bindings/java/java.mk BUILD=$(BUILD) $(JARFILE) $(JDIR)/test-classes/.stamp
	@$(JAVA) -cp $(JARFILE):$(JDIR)/test-classes org.neatbiped.examples.StepBench $(abspath data/champions/v6/female-p50.json)

# mvn install without Maven: the jar and the pom into ~/.m2 (for hosts without network).
java-install: java
	mvn -q -o install:install-file -Dfile=$(JARFILE) -DpomFile=bindings/java/pom.xml || \
	  { echo "java-install: mvn not available offline; use: cd bindings/java && mvn install"; exit 1; }

# ASan + UBSan: the JNI library built with the sanitizers against $(ASAN_BUILD)'s SAN=1 library,
# the suite run in the JVM with libasan preloaded. The JVM uses SIGSEGV itself (implicit null
# checks, safepoints), so ASan must leave that signal alone (handle_segv=0); leak checks are off
# (the JVM keeps its memory to exit).
ASAN_BUILD ?= $(BUILD)-asan
ASAN_RT = $(shell $(CC) -print-file-name=libasan.so) $(shell $(CC) -print-file-name=libubsan.so)
java-asan-test:
	@$(MAKE) --no-print-directory -f bindings/java/java.mk BUILD=$(ASAN_BUILD) SAN=1 java-test \
	  JAVA_PRELOAD='NB_SANITIZED=1 LD_PRELOAD="$(ASAN_RT)" ASAN_OPTIONS=handle_segv=0:detect_leaks=0:allow_user_segv_handler=1 UBSAN_OPTIONS=halt_on_error=1'
