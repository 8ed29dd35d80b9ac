# adaptive_bt — one-command set-up, build and test on Debian 12.
#   make run    set up, build, run the demo (through roslaunch; make run-lockstep: without ROS)
#   make test   set up, build, run every test (ctest)
# See README.md for the other targets.

SHELL := /bin/bash
# Debian's python3 must come first: a pyenv/conda python3 breaks catkin and pluginlib's cmake.
export PATH := /usr/bin:/bin:$(PATH)
# Keep ROS's logs, rospack cache and rostest results inside the build tree.
export ROS_HOME := $(CURDIR)/build/ros_home
export ROS_LANG_DISABLE := genlisp:geneus:gennodejs

BUILD_DIR := build
ASAN_DIR := build-asan
FUZZ_DIR := build-fuzz
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
FUZZ_SECONDS ?= 60
BENCH_CPU ?= 1

# Every Debian package the project needs (build, tests, benchmarks, fuzzing, formatting), the
# operator's ROS tools (ros-core: rostopic, rosnode, rosservice, rosparam, rosbag, roslaunch)
# and matplotlib for the run reports (tools/report).
DEB_PACKAGES := \
  build-essential cmake g++ make python3 \
  catkin libroscpp-dev pluginlib-dev librostest-dev python3-rostest rosout rosbash \
  libnodelet-dev libnodeletlib-dev libnodeletlib-tools libactionlib-dev libactionlib-msgs-dev \
  python3-actionlib-msgs libsensor-msgs-dev libstd-msgs-dev libgeometry-msgs-dev \
  libtf2-ros-dev libtf2-eigen-dev ros-message-generation ros-std-msgs ros-actionlib-msgs \
  ros-geometry-msgs ros-sensor-msgs ros-rosgraph-msgs libstd-srvs-dev ros-std-srvs python3-std-srvs \
  libtinyxml2-dev libsqlite3-dev libeigen3-dev libyaml-cpp-dev \
  libapriltag-dev libopencv-core-dev libopencv-imgproc-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  libompl-dev libfcl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev \
  clang libclang-rt-14-dev clang-format util-linux \
  ros-core python3-rospy python3-matplotlib

SETUP_STAMP := $(BUILD_DIR)/.setup-$(shell echo $(DEB_PACKAGES) | md5sum | cut -c1-8)

.PHONY: all setup build test test-asan bench bench-reaction fuzz run run-lockstep models format clean

all: build

setup: $(SETUP_STAMP)

# Installs what is missing with apt-get (as root, or through sudo); runs apt-get update first
# when a needed package has no install candidate (a fresh machine has empty package lists).
$(SETUP_STAMP):
	@set -e; \
	missing=""; \
	for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}\n' "$$p" 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  SUDO=""; [ "$$(id -u)" -ne 0 ] && SUDO="sudo"; \
	  echo "setup: installing:$$missing"; \
	  need_update=0; \
	  for p in $$missing; do \
	    cand=$$(apt-cache policy "$$p" 2>/dev/null | awk '/Candidate:/ {print $$2}'); \
	    if [ -z "$$cand" ] || [ "$$cand" = "(none)" ]; then need_update=1; fi; \
	  done; \
	  if [ $$need_update -eq 1 ]; then $$SUDO apt-get update -q; fi; \
	  $$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $$missing; \
	else \
	  echo "setup: all $(words $(DEB_PACKAGES)) Debian packages are installed"; \
	fi
	@mkdir -p $(BUILD_DIR) && touch $@

$(BUILD_DIR)/Makefile: CMakeLists.txt | $(SETUP_STAMP)
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPYTHON_EXECUTABLE=/usr/bin/python3

build: $(SETUP_STAMP) $(BUILD_DIR)/Makefile
	cmake --build $(BUILD_DIR) -j$(JOBS)
	cmake --build $(BUILD_DIR) -j$(JOBS) --target tests

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)

# ROS-free libraries and their unit tests under AddressSanitizer + UndefinedBehaviorSanitizer.
test-asan: $(SETUP_STAMP)
	cmake -S . -B $(ASAN_DIR) -DADAPTIVE_BT_ROS_FREE_ONLY=ON -DADAPTIVE_BT_BENCH=OFF -DCMAKE_BUILD_TYPE=Debug \
	  -DCMAKE_CXX_FLAGS="-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
	cmake --build $(ASAN_DIR) -j$(JOBS)
	cd $(ASAN_DIR) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1 \
	  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ctest --output-on-failure -j$(JOBS)

# Benchmarks pinned to one core; figures go to docs/performance.md by hand.
bench: build
	@for t in flat_sequence_100 reactive_10_conditions; do \
	  printf "%-28s " "$$t"; taskset -c $(BENCH_CPU) $(BUILD_DIR)/bin/bt_run --bench-ticks 100000 ../shared/design/bench_trees/$$t.xml; \
	done
	@printf "%-28s " "hierarchical_1000"; taskset -c $(BENCH_CPU) $(BUILD_DIR)/bin/bt_run --bench-load 200 ../shared/design/bench_trees/hierarchical_1000.xml
	taskset -c $(BENCH_CPU) $(BUILD_DIR)/bin/bench_engine --benchmark_min_time=0.2
	taskset -c $(BENCH_CPU) $(BUILD_DIR)/bin/bench_adaptive --benchmark_min_time=0.2
	taskset -c $(BENCH_CPU) $(BUILD_DIR)/bin/bench_sim --benchmark_min_time=0.2
	taskset -c $(BENCH_CPU) $(BUILD_DIR)/bin/bench_perception --benchmark_min_time=0.2
	taskset -c $(BENCH_CPU) $(BUILD_DIR)/bin/bench_planning --benchmark_min_time=0.2

# The stop path's reaction latency under ROS, 10,000 crossings in one manager, then with the
# executor as a separate process (docs/performance.md). Not pinned: it runs several threads.
# BENCH_REACTION_ARGS="--thread-priority 10 --busy-cpus" measures the tuned configuration
# (docs/performance.md, "Reaction latency").
BENCH_REACTION_ARGS ?=
bench-reaction: build
	ROS_PACKAGE_PATH=$(CURDIR) ROS_HOME=$(CURDIR)/$(BUILD_DIR)/ros_home $(BUILD_DIR)/catkin_generated/env_cached.sh $(BUILD_DIR)/bin/bench_reaction $(BENCH_REACTION_ARGS)
	ROS_PACKAGE_PATH=$(CURDIR) ROS_HOME=$(CURDIR)/$(BUILD_DIR)/ros_home $(BUILD_DIR)/catkin_generated/env_cached.sh $(BUILD_DIR)/bin/bench_reaction --separate-process $(BENCH_REACTION_ARGS)

# libFuzzer on the XML loader, the script parser and adaptive tasks, FUZZ_SECONDS each.
# Undefined behaviour stops the run like a crash (-fno-sanitize-recover), so it leaves an
# input behind. Crashes land in build-fuzz/artifacts; copy each into
# test/fuzz/<target>_corpus/ so `make test` replays it.
fuzz: $(SETUP_STAMP)
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_DIR) -DADAPTIVE_BT_ROS_FREE_ONLY=ON -DADAPTIVE_BT_FUZZ=ON \
	  -DADAPTIVE_BT_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
	cmake --build $(FUZZ_DIR) -j$(JOBS) --target fuzz_xml_loader fuzz_script_parser fuzz_adaptive_task
	@mkdir -p $(FUZZ_DIR)/artifacts $(FUZZ_DIR)/corpus/xml $(FUZZ_DIR)/corpus/script $(FUZZ_DIR)/corpus/adaptive
	$(FUZZ_DIR)/fuzz/fuzz_xml_loader -max_total_time=$(FUZZ_SECONDS) -timeout=10 -max_len=8192 \
	  -artifact_prefix=$(FUZZ_DIR)/artifacts/ -dict=test/fuzz/xml.dict $(FUZZ_DIR)/corpus/xml test/fuzz/xml_loader_corpus
	$(FUZZ_DIR)/fuzz/fuzz_script_parser -max_total_time=$(FUZZ_SECONDS) -timeout=10 -max_len=1024 \
	  -artifact_prefix=$(FUZZ_DIR)/artifacts/ -dict=test/fuzz/script.dict $(FUZZ_DIR)/corpus/script test/fuzz/script_parser_corpus
	$(FUZZ_DIR)/fuzz/fuzz_adaptive_task -max_total_time=$(FUZZ_SECONDS) -timeout=10 -max_len=8192 \
	  -artifact_prefix=$(FUZZ_DIR)/artifacts/ -dict=test/fuzz/adaptive.dict $(FUZZ_DIR)/corpus/adaptive test/fuzz/adaptive_task_corpus

# The demo through roslaunch (tools/run_demo.sh): its own master on port 11411 (or the next free
# one), launch/needle_valve_tighten.launch at twice real time, the goal with run_task, a summary.
run: build
	@echo "== adaptive_bt demo on the simulated robot under ROS, in one nodelet manager: the Z1 perceives the"
	@echo "== needle valve, plans its grasp, and an adaptive task tightens it from an unknown tightness with two"
	@echo "== wrist strategies (launch/needle_valve_tighten.launch). The same in lockstep: make run-lockstep."
	tools/run_demo.sh --build $(BUILD_DIR)

# The same task in lockstep simulation, without ROS (build/bin/sim_demo), and the engine alone.
run-lockstep: build
	@echo "== adaptive_bt demo, in lockstep simulation: the Z1 grasps the needle valve head-on and an adaptive"
	@echo "== task tightens it from an unknown tightness with two wrist strategies (trees/tasks/needle_valve_tighten_wrist.xml)."
	@echo "== The paper's full task set arrives with the next milestones; docs/sim.md says what is simulated."
	$(BUILD_DIR)/bin/sim_demo
	@echo "== the same engine without a robot: an adaptive task with scripted stand-in strategies"
	$(BUILD_DIR)/bin/bt_run trees/examples/adaptive_task.xml 2>/dev/null

# The Groot2 model (TreeNodesModel) of every shipped tree, refreshed from what it uses and what
# bt_run --models says (docs/engine.md, "Groot2"); ctest's tree_models_test checks it. Only bt_run
# is built. MODEL_TREES names other files.
MODEL_TREES ?= $(shell find trees -name '*.xml' | sort)
models: $(SETUP_STAMP) $(BUILD_DIR)/Makefile
	cmake --build $(BUILD_DIR) -j$(JOBS) --target bt_run
	$(BUILD_DIR)/bin/bt_run --plugins shipped --write-models $(MODEL_TREES)

format:
	find core plugins conditions strategies sim perception planning nodelets tools test bench \( -name '*.cpp' -o -name '*.h' \) -print0 | xargs -0 clang-format -i

clean:
	rm -rf $(BUILD_DIR) $(ASAN_DIR) $(FUZZ_DIR)
