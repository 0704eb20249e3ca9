// The recorder's producer side runs in the executive's step: push() and
// push_event() must not touch the heap, with or without column selection and
// decimation. This binary replaces operator new to count the calling thread's.
#include <gtest/gtest.h>

#include "cadmus/record/log_recorder.hpp"
#include "support/allocation_counter.hpp"
#include "test_record_support.hpp"

namespace {

using namespace cadmus::record;
using namespace cadmus::record::test;
using cadmus::test::thread_allocations;

void expect_pushes_do_not_allocate(const LogRecorderOptions& options) {
  ScratchDir dir;
  LogRecorder recorder(dir / "rt.log", layout_with(6), {}, options);
  const auto record = awkward_record(1, 6);
  cadmus::run::EventRecord event;
  event.kind = cadmus::run::EventKind::set_variable;
  ASSERT_GT(thread_allocations, 0) << "the counting operator new is not in use";
  const long before = thread_allocations;
  for (int k = 0; k < 100000; ++k) {
    recorder.push(record);
    if (k % 100 == 0) recorder.push_event(event);
  }
  EXPECT_EQ(thread_allocations - before, 0);
  recorder.close();
  EXPECT_GT(recorder.written(), 0u);
}

TEST(RecordNoAllocation, PushesAllColumns) { expect_pushes_do_not_allocate({}); }

TEST(RecordNoAllocation, PushesChosenColumnsEveryThird) {
  LogRecorderOptions o;
  o.variables = {"c5", "c0"};
  o.every = 3;
  expect_pushes_do_not_allocate(o);
}

}  // namespace
