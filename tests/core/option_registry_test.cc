// A named choice (core/option_registry.h NamedChoice): each name spelled once, beside its value,
// read back as the member's name; an unknown name leaves the member as it was.
#include "core/option_registry.h"

#include <gtest/gtest.h>

namespace mannequin {
namespace {

enum class Pace { kSlow, kFast };

struct PaceOptions {
  Pace pace = Pace::kSlow;
};

TEST(OptionRegistry, NamedChoiceSpellsEachNameOnce) {
  OptionRegistry<PaceOptions> r;
  r.NamedChoice<Pace>("pace", "How fast", {{"slow", Pace::kSlow}, {"fast", Pace::kFast}},
                      [](PaceOptions& o) -> Pace& { return o.pace; });
  const auto& field = r.Get("pace");
  EXPECT_EQ(field.kind, OptionKind::kChoice);
  EXPECT_EQ(field.choices, (std::vector<std::string>{"slow", "fast"}));
  EXPECT_EQ(field.HelpText(), "How fast: slow or fast");
  PaceOptions options;
  EXPECT_EQ(field.ValueText(options), "slow");
  ASSERT_TRUE(field.choose(options, "fast"));
  EXPECT_EQ(options.pace, Pace::kFast);
  EXPECT_EQ(field.ValueText(options), "fast");
  EXPECT_FALSE(field.choose(options, "Fast"));
  EXPECT_EQ(options.pace, Pace::kFast);
}

}  // namespace
}  // namespace mannequin
