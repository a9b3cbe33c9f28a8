// Stippling method names: every method round-trips, case is ignored, a near miss is named.
#include <gtest/gtest.h>

#include <string>

#include "scribble/error.hpp"
#include "scribble/stipple.hpp"

namespace scribble {
namespace {

TEST(MethodNameTest, RoundTripsInAnyCase) {
  for (StippleMethod m : {StippleMethod::kCccvt, StippleMethod::kWcvt, StippleMethod::kSample}) {
    const std::string name(stipple_method_name(m));
    EXPECT_EQ(parse_stipple_method(name), m) << name;
  }
  EXPECT_EQ(parse_stipple_method("WCVT"), StippleMethod::kWcvt);
  EXPECT_EQ(parse_stipple_method("CcCvt"), StippleMethod::kCccvt);
  EXPECT_EQ(parse_stipple_method("Sample"), StippleMethod::kSample);
}

std::string method_error(std::string_view name) {
  try {
    parse_stipple_method(name);
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "method");
    return e.reason();
  }
  ADD_FAILURE() << "no error for " << name;
  return "";
}

TEST(MethodNameTest, UnknownNamesTheClosestMethod) {
  const std::string near = method_error("smaple");
  EXPECT_NE(near.find("did you mean 'sample'?"), std::string::npos) << near;
  EXPECT_NE(near.find("(cccvt, wcvt, sample)"), std::string::npos) << near;
  EXPECT_NE(method_error("cvt").find("did you mean 'wcvt'?"), std::string::npos);
  const std::string far = method_error("lloyd");
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  EXPECT_NE(far.find("unknown method 'lloyd'"), std::string::npos) << far;
}

}  // namespace
}  // namespace scribble
