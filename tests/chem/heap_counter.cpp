// test_chem counts its heap as test_base does (tests/base/heap.h): the memory bounds of
// bounds_test.cpp are asserted on bytes.
#include "base/heap.cpp"  // NOLINT(bugprone-suspicious-include)
