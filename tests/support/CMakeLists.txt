# The one place of test support (added first by tests/CMakeLists.txt):
#   wait.h            WaitUntil, the one bounded wait
#   test_domain.h     TestDomain, the DDS domain of a test process (held by a lock file)
#   test_domain.sh    the same for the shell tests (VERGE_TEST_DOMAIN)
#   ports.h           FreeUdpPort(s): CAN-over-UDP ports taken from the kernel
#   free_ports.py     the same for the shell tests
#   child_process.h   ChildProcess, the one child-process class
#   deployment.h      the multi-process tests' fresh directory, scheduler config and killed-task check
#   component_fixture.h  ComponentFixture: domain, folder, task and buses of a sim_head + component test
#   frame_plans.h     PlanOf, CyclesOf: a task's plan in a frame of the scheduler's log (verge_scheduler)
#   paths.h           Bin: the project's executables in the build tree
#   components.h      the real components' learned files, configuration and a scheduler-role peer (verge_dds)
#   photo_pose_set.h  rendered stereo pairs of the matcher measurements
#   early_thread_preload.c  a thread before main() for the shutdown tests
# verge_test_support is the compiled part; every test (verge_add_test) and the
# tools of tools/ that drive processes link it, and include "support/...".
add_library(verge_test_support STATIC child_process.cpp ports.cpp)
target_include_directories(verge_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(verge_test_support PUBLIC Threads::Threads)

# A thread before main() with an empty signal mask, preloaded into children
# by the shutdown tests (as OpenBLAS's library constructor starts one).
add_library(early_thread_preload SHARED early_thread_preload.c)
target_link_libraries(early_thread_preload PRIVATE Threads::Threads)
target_compile_options(early_thread_preload PRIVATE -fno-sanitize=all)
target_link_options(early_thread_preload PRIVATE -fno-sanitize=all)

# test_domain.sh: concurrent shells from the same candidate get different
# domains, each released at exit (TestDomain()'s C++ twin: TestDomain.* in tests/common).
add_test(NAME support_test_domain COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test_test_domain.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(support_test_domain PROPERTIES LABELS common TIMEOUT 60)
