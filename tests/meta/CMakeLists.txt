# The meta-test (label meta): every fixtures/must_fail/ scenario must fail with its expected
# explanation on every seed it is run with, and every fixtures/must_fail/controls/ scenario must
# pass, so the bench is shown both to catch a mis-wired robot and not to fail everything.
hil_add_gtest(hil_meta_tests
  LABELS meta
  SOURCES must_fail_test.cpp
  LIBS hil::bench_scenario)
