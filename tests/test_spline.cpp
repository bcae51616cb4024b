#include <gtest/gtest.h>
// Placeholder, replaced by the real tests of this file.
