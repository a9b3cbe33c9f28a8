// The library names the option field at fault; the CLI reports the flag. Every flag in the one
// table must exist on the command the table names.
#include "option_flags.hpp"

#include <gtest/gtest.h>

#include <string>

#include "cli/run.hpp"
#include "support/synthetic.hpp"

namespace scribble::cli {
namespace {

TEST(OptionFlags, EveryMappedFlagExistsOnItsCommand) {
  const std::string dir = test::temp_dir();
  for (const OptionFlag& f : option_flags()) {
    const test::Result r = test::run_scribble(std::string(f.command) + " --help", dir);
    SCOPED_TRACE(std::string(f.field) + " -> " + std::string(f.flag));
    ASSERT_EQ(r.code, 0);
    EXPECT_NE(r.out.find(std::string(f.flag) + " "), std::string::npos);
  }
}

TEST(OptionFlags, UnmappedFieldsAreShownAsTheyAre) {
  EXPECT_EQ(flag_for_field("max_iterations"), "--iterations");
  EXPECT_EQ(flag_for_field("ssim_window_sigma"), "ssim_window_sigma");
}

}  // namespace
}  // namespace scribble::cli
