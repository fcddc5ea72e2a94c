# What `cmake --graphviz` draws (tools/architecture.py, docs/ARCHITECTURE.md):
# the project's libraries and executables, without tests, benchmarks, fuzzers,
# test peers and external libraries.
set(GRAPHVIZ_EXTERNAL_LIBS FALSE)
set(GRAPHVIZ_GENERATE_PER_TARGET FALSE)
set(GRAPHVIZ_GENERATE_DEPENDERS FALSE)
set(GRAPHVIZ_IGNORE_TARGETS "^test_;_test$;^fuzz_;^bench;_bench$;_peer$;^verge_kernel_test;^early_thread;^verge_test_support;^components_latency;^verge_soak;^verge_reliability_study;^cyclone;^gmock;^gtest")
