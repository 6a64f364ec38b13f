// Options registered once, bound everywhere (COLMAP's option manager is the model): each field
// of an options struct is registered with its name (the YAML key; the CLI flag is --name with
// '-' for '_'), what it holds (a number with its unit, a whole number, yes/no, one of named
// choices), a one-line help and its check, and read and written through an accessor, so that
// a nested member (loss.scale) registers like a plain one. io/ binds the fields to YAML keys
// (io/yaml/option_yaml.h), app/ to CLI11 flags (app/option_flags.h), from the same
// registration, so that the two cannot drift apart.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mannequin {

enum class OptionKind { kNumber, kInteger, kBool, kChoice };

// "none, huber or cauchy": a choice's names, for help and messages.
inline std::string OptionChoiceNames(const std::vector<std::string>& choices) {
  std::string names;
  for (std::size_t i = 0; i < choices.size(); ++i)
    names += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  return names;
}

template <typename Options>
struct OptionField {
  std::string name;  // snake_case: the YAML key; the flag is --name with dashes
  OptionKind kind = OptionKind::kNumber;
  std::string unit;  // kNumber: "m", "m per rad", "" (dimensionless)
  std::string help;  // one line, without the unit
  // kNumber, kInteger: the value.
  std::function<double&(Options&)> number;
  std::function<int&(Options&)> integer;
  // kBool.
  std::function<bool&(Options&)> flag;
  // kChoice: the names, and setting the field by one (false for a name not among them).
  std::vector<std::string> choices;
  std::function<bool(Options&, std::string_view)> choose;
  // kNumber, kInteger: what is wrong with a value ("expected an integer >= 1"), or nullopt.
  std::function<std::optional<std::string>(double)> check;

  // "Scale of the robust loss (m)", "Robust loss: none, huber or cauchy".
  std::string HelpText() const {
    if (kind == OptionKind::kChoice) return help + ": " + OptionChoiceNames(choices);
    return unit.empty() ? help : help + " (" + unit + ")";
  }
  // "--loss-scale".
  std::string Flag() const {
    std::string flag = "--" + name;
    for (char& c : flag)
      if (c == '_') c = '-';
    return flag;
  }
};

template <typename Options>
class OptionRegistry {
 public:
  using Field = OptionField<Options>;

  OptionRegistry& Number(std::string name, std::string unit, std::string help,
                         std::function<double&(Options&)> ref,
                         std::function<std::optional<std::string>(double)> check = {}) {
    Field f = Make(std::move(name), OptionKind::kNumber, std::move(help));
    f.unit = std::move(unit);
    f.number = std::move(ref);
    f.check = std::move(check);
    fields_.push_back(std::move(f));
    return *this;
  }
  OptionRegistry& Integer(std::string name, std::string help, std::function<int&(Options&)> ref,
                          std::function<std::optional<std::string>(double)> check = {}) {
    Field f = Make(std::move(name), OptionKind::kInteger, std::move(help));
    f.integer = std::move(ref);
    f.check = std::move(check);
    fields_.push_back(std::move(f));
    return *this;
  }
  OptionRegistry& Bool(std::string name, std::string help, std::function<bool&(Options&)> ref) {
    Field f = Make(std::move(name), OptionKind::kBool, std::move(help));
    f.flag = std::move(ref);
    fields_.push_back(std::move(f));
    return *this;
  }
  OptionRegistry& Choice(std::string name, std::string help, std::vector<std::string> choices,
                         std::function<bool(Options&, std::string_view)> choose) {
    Field f = Make(std::move(name), OptionKind::kChoice, std::move(help));
    f.choices = std::move(choices);
    f.choose = std::move(choose);
    fields_.push_back(std::move(f));
    return *this;
  }

  const std::vector<Field>& fields() const { return fields_; }
  // The field named `name`, or nullptr.
  const Field* Find(std::string_view name) const {
    for (const Field& f : fields_)
      if (f.name == name) return &f;
    return nullptr;
  }
  // Every name, in registration order (for a reader's list of allowed keys).
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const Field& f : fields_) names.push_back(f.name);
    return names;
  }

 private:
  static Field Make(std::string name, OptionKind kind, std::string help) {
    Field f;
    f.name = std::move(name);
    f.kind = kind;
    f.help = std::move(help);
    return f;
  }

  std::vector<Field> fields_;
};

}  // namespace mannequin
