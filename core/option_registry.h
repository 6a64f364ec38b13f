// Options registered once, bound everywhere (COLMAP's option manager is the model): each field
// of an options struct is registered beside the struct with its name (the YAML key; the CLI
// flag is --name with '-' for '_' unless the registration names another), what it holds (a
// number with its unit, a length, a whole number, yes/no, one of named choices, a text, or a
// structured YAML value with its own reader), a one-line help and its check, and read and
// written through an accessor, so that a nested member (loss.scale) registers like a plain one
// and a registry of a member struct (LossOptions) is included whole (Include). io/ binds the
// fields to YAML keys (io/yaml/option_yaml.h), app/ to CLI11 flags (app/option_flags.h), from
// the same registration, so that the two cannot drift apart. Core: no CLI11, no yaml-cpp.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace mannequin {

enum class OptionKind {
  kNumber,     // a double, with its unit ("m", "m per rad", "" dimensionless)
  kLength,     // a double in metres; the CLI also takes a unit suffix (10mm, 1cm)
  kInteger,    // an int
  kBool,       // yes/no: a YAML true/false, a CLI flag without a value
  kChoice,     // one of named choices
  kText,       // a string (a path, a name)
  kStructured  // a YAML key whose value has its own reader (a map, a list): no flag
};

// Where a field is bound: both (the rule), or only one of them where the contract (SPEC) has
// the key or the flag alone.
enum class OptionScope { kEverywhere, kFileOnly, kCliOnly };

// "none, huber or cauchy": a choice's names, for help and messages.
inline std::string OptionChoiceNames(const std::vector<std::string>& choices) {
  std::string names;
  for (std::size_t i = 0; i < choices.size(); ++i)
    names += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  return names;
}

// "0.02", "100": a number as CLI11 prints a default (stream formatting).
inline std::string OptionNumberText(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

template <typename Options>
struct OptionField {
  std::string name;  // snake_case: the YAML key; the flag is --name with dashes
  OptionKind kind = OptionKind::kNumber;
  OptionScope scope = OptionScope::kEverywhere;
  std::string flag_name;  // the CLI flag when it is not --name ("--floor"), else ""
  std::string unit;       // kNumber: "m", "m per rad", "" (dimensionless); kLength: "m"
  std::string help;       // one line, without the unit
  // kNumber, kLength: the value, or (optional_number) a value that may be unset.
  std::function<double&(Options&)> number;
  std::function<std::optional<double>&(Options&)> optional_number;
  std::function<int&(Options&)> integer;  // kInteger
  std::function<bool&(Options&)> flag;    // kBool
  bool inverted = false;  // kBool: the option is the member's negation (neutral: !fit_posture)
  std::function<std::string&(Options&)> text;  // kText
  // kText: what is wrong with a text ("expected one of x, y, z, -x, -y, -z, got 'w'"), or
  // nullopt; run by the CLI's flag, the YAML key and the manifest alike (SetText). Unset: any.
  // An empty text is a text field's "not given" (the file's, the inferred): never checked.
  std::function<std::optional<std::string>(std::string_view)> check_text;
  // kChoice: the names, setting the field by one (false for a name not among them), and the
  // name of the value it holds.
  std::vector<std::string> choices;
  std::function<bool(Options&, std::string_view)> choose;
  std::function<std::string(Options&)> chosen;
  // kNumber, kLength, kInteger: what is wrong with a value ("expected an integer >= 1"), or
  // nullopt.
  std::function<std::optional<std::string>(double)> check;
  // kLength on the CLI: what is wrong with a value typed without a unit (the text, trimmed, and
  // its metres: "5" for a gate is surely millimetres), or nullopt. Unset: any bare number.
  std::function<std::optional<std::string>(std::string_view, double)> check_bare;

  bool InFile() const { return scope != OptionScope::kCliOnly; }
  bool OnCli() const { return scope != OptionScope::kFileOnly && kind != OptionKind::kStructured; }

  // "Scale of the robust loss (m)", "Robust loss: none, huber or cauchy".
  std::string HelpText() const {
    if (kind == OptionKind::kChoice) return help + ": " + OptionChoiceNames(choices);
    // A length's help says "a length": the flag takes 10mm, 1cm, 0.01m.
    return unit.empty() || kind == OptionKind::kLength ? help : help + " (" + unit + ")";
  }
  // "--loss-scale".
  std::string Flag() const {
    if (!flag_name.empty()) return flag_name;
    std::string flag = "--" + name;
    for (char& c : flag)
      if (c == '_') c = '-';
    return flag;
  }
  // The value `options` holds, as text: "0.02", "true", "huber", "" (unset or structured).
  std::string ValueText(Options options) const {
    switch (kind) {
      case OptionKind::kNumber:
      case OptionKind::kLength:
        if (optional_number) {
          const auto& value = optional_number(options);
          return value ? OptionNumberText(*value) : "";
        }
        return OptionNumberText(number(options));
      case OptionKind::kInteger:
        return std::to_string(integer(options));
      case OptionKind::kBool:
        return Yes(options) ? "true" : "false";
      case OptionKind::kChoice:
        return chosen(options);
      case OptionKind::kText:
        return text(options);
      case OptionKind::kStructured:
        return "";
    }
    return "";
  }
  // kNumber, kLength, kInteger: checks `value` and sets it; what is wrong with it otherwise
  // (the field keeps its value).
  std::optional<std::string> SetNumber(Options& options, double value) const {
    if (check) {
      if (auto why = check(value)) return why;
    }
    if (kind == OptionKind::kInteger) {
      integer(options) = static_cast<int>(value);
    } else if (optional_number) {
      optional_number(options) = value;
    } else {
      number(options) = value;
    }
    return std::nullopt;
  }
  // kText: checks `value` and sets it; what is wrong with it otherwise (the field keeps its
  // value).
  std::optional<std::string> SetText(Options& options, std::string_view value) const {
    if (check_text && !value.empty()) {
      if (auto why = check_text(value)) return why;
    }
    text(options) = std::string(value);
    return std::nullopt;
  }
  // kBool: the option's value (the member's, or its negation), and setting it.
  bool Yes(Options& options) const { return flag(options) != inverted; }
  void SetYes(Options& options, bool yes) const { flag(options) = yes != inverted; }
  // Copies this field's value from `from` to `to` (a flag given over a file's value).
  void Assign(Options& to, Options from) const {
    switch (kind) {
      case OptionKind::kNumber:
      case OptionKind::kLength:
        if (optional_number) {
          optional_number(to) = optional_number(from);
        } else {
          number(to) = number(from);
        }
        return;
      case OptionKind::kInteger:
        integer(to) = integer(from);
        return;
      case OptionKind::kBool:
        flag(to) = flag(from);
        return;
      case OptionKind::kChoice:
        choose(to, chosen(from));
        return;
      case OptionKind::kText:
        text(to) = text(from);
        return;
      case OptionKind::kStructured:
        throw std::logic_error("option " + name + " is structured: no flag to assign from");
    }
  }
};

template <typename Options>
class OptionRegistry {
 public:
  using Field = OptionField<Options>;
  using Check = std::function<std::optional<std::string>(double)>;

  OptionRegistry& Number(std::string name, std::string unit, std::string help,
                         std::function<double&(Options&)> ref, Check check = {}) {
    Field& f = Add(std::move(name), OptionKind::kNumber, std::move(help));
    f.unit = std::move(unit);
    f.number = std::move(ref);
    f.check = std::move(check);
    return *this;
  }
  // A number that may be unset (stature: "the model file's").
  OptionRegistry& OptionalNumber(std::string name, std::string unit, std::string help,
                                 std::function<std::optional<double>&(Options&)> ref,
                                 Check check = {}) {
    Field& f = Add(std::move(name), OptionKind::kNumber, std::move(help));
    f.unit = std::move(unit);
    f.optional_number = std::move(ref);
    f.check = std::move(check);
    return *this;
  }
  OptionRegistry& Length(std::string name, std::string help, std::function<double&(Options&)> ref,
                         Check check = {}) {
    Field& f = Add(std::move(name), OptionKind::kLength, std::move(help));
    f.unit = "m";
    f.number = std::move(ref);
    f.check = std::move(check);
    return *this;
  }
  OptionRegistry& OptionalLength(std::string name, std::string help,
                                 std::function<std::optional<double>&(Options&)> ref,
                                 Check check = {}) {
    Field& f = Add(std::move(name), OptionKind::kLength, std::move(help));
    f.unit = "m";
    f.optional_number = std::move(ref);
    f.check = std::move(check);
    return *this;
  }
  OptionRegistry& Integer(std::string name, std::string help, std::function<int&(Options&)> ref,
                          Check check = {}) {
    Field& f = Add(std::move(name), OptionKind::kInteger, std::move(help));
    f.integer = std::move(ref);
    f.check = std::move(check);
    return *this;
  }
  OptionRegistry& Bool(std::string name, std::string help, std::function<bool&(Options&)> ref) {
    Add(std::move(name), OptionKind::kBool, std::move(help)).flag = std::move(ref);
    return *this;
  }
  // A yes/no option that is the negation of the member `ref` (fixed_origin: !fit_translation).
  OptionRegistry& NegatedBool(std::string name, std::string help,
                              std::function<bool&(Options&)> ref) {
    Field& f = Add(std::move(name), OptionKind::kBool, std::move(help));
    f.flag = std::move(ref);
    f.inverted = true;
    return *this;
  }
  OptionRegistry& Choice(std::string name, std::string help, std::vector<std::string> choices,
                         std::function<bool(Options&, std::string_view)> choose,
                         std::function<std::string(Options&)> chosen) {
    Field& f = Add(std::move(name), OptionKind::kChoice, std::move(help));
    f.choices = std::move(choices);
    f.choose = std::move(choose);
    f.chosen = std::move(chosen);
    return *this;
  }
  // A choice among named values of one member: each name spelled once, beside its value
  // (`{{"auto", FloorMode::kAuto}, {"keep", FloorMode::kKeep}}`); the value shown is the
  // name of the member's value.
  template <typename Value>
  OptionRegistry& NamedChoice(std::string name, std::string help,
                              std::vector<std::pair<std::string, Value>> named,
                              std::function<Value&(Options&)> ref) {
    std::vector<std::string> names;
    for (const auto& entry : named) names.push_back(entry.first);
    auto table =
        std::make_shared<const std::vector<std::pair<std::string, Value>>>(std::move(named));
    return Choice(
        std::move(name), std::move(help), std::move(names),
        [table, ref](Options& o, std::string_view text) {
          for (const auto& [n, value] : *table) {
            if (n != text) continue;
            ref(o) = value;
            return true;
          }
          return false;
        },
        [table, ref](Options& o) {
          for (const auto& [n, value] : *table)
            if (ref(o) == value) return n;
          return std::string();
        });
  }
  OptionRegistry& Text(std::string name, std::string help,
                       std::function<std::string&(Options&)> ref) {
    Add(std::move(name), OptionKind::kText, std::move(help)).text = std::move(ref);
    return *this;
  }
  // A YAML key read by its own reader (weights: a map from joint name): registered so that
  // the file's allowed keys are the registry's, never a second list.
  OptionRegistry& Structured(std::string name, std::string help) {
    Add(std::move(name), OptionKind::kStructured, std::move(help)).scope = OptionScope::kFileOnly;
    return *this;
  }

  // Modifiers of the field registered last.
  OptionRegistry& FlagName(std::string flag) {
    Last().flag_name = std::move(flag);
    return *this;
  }
  // kLength: a check of a number typed on the CLI without a unit (OptionField::check_bare).
  OptionRegistry& BareNumberCheck(
      std::function<std::optional<std::string>(std::string_view, double)> check) {
    Last().check_bare = std::move(check);
    return *this;
  }
  // kText: the check of its value (OptionField::check_text).
  OptionRegistry& TextCheck(std::function<std::optional<std::string>(std::string_view)> check) {
    if (Last().kind != OptionKind::kText)
      throw std::logic_error("option " + Last().name + " is not a text: no text check");
    Last().check_text = std::move(check);
    return *this;
  }
  OptionRegistry& FileOnly() {
    Last().scope = OptionScope::kFileOnly;
    return *this;
  }
  OptionRegistry& CliOnly() {
    Last().scope = OptionScope::kCliOnly;
    return *this;
  }

  // Every field of `inner` (the registry of a member struct, e.g. LossOptions), reached
  // through `member`: LossOptions registers once, AlignOptions and IkOptions include it.
  template <typename Inner>
  OptionRegistry& Include(const OptionRegistry<Inner>& inner,
                          std::type_identity_t<std::function<Inner&(Options&)>> member) {
    for (const auto& in : inner.fields()) fields_.push_back(Lift(in, member));
    return *this;
  }

  const std::vector<Field>& fields() const { return fields_; }
  // The field named `name`, or nullptr.
  const Field* Find(std::string_view name) const {
    for (const Field& f : fields_)
      if (f.name == name) return &f;
    return nullptr;
  }
  // The field `name`; a name not registered is a programming error.
  const Field& Get(std::string_view name) const {
    const Field* field = Find(name);
    if (field == nullptr) throw std::logic_error("no option field " + std::string(name));
    return *field;
  }
  // Every name the file may hold, in registration order (the reader's allowed keys).
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const Field& f : fields_)
      if (f.InFile()) names.push_back(f.name);
    return names;
  }

 private:
  Field& Add(std::string name, OptionKind kind, std::string help) {
    if (Find(name) != nullptr) throw std::logic_error("option field " + name + " registered twice");
    Field& f = fields_.emplace_back();
    f.name = std::move(name);
    f.kind = kind;
    f.help = std::move(help);
    return f;
  }
  Field& Last() {
    if (fields_.empty()) throw std::logic_error("no option field to modify");
    return fields_.back();
  }

  // `ref` of the inner struct as a ref of the outer one.
  template <typename Inner, typename Ref>
  static auto Through(const Ref& ref, const std::function<Inner&(Options&)>& member) {
    using Result = decltype(ref(std::declval<Inner&>()));
    return ref ? std::function<Result(Options&)>(
                     [ref, member](Options& o) -> Result { return ref(member(o)); })
               : std::function<Result(Options&)>();
  }
  template <typename Inner>
  static Field Lift(const OptionField<Inner>& in, const std::function<Inner&(Options&)>& member) {
    Field f;
    f.name = in.name;
    f.kind = in.kind;
    f.scope = in.scope;
    f.flag_name = in.flag_name;
    f.unit = in.unit;
    f.help = in.help;
    f.number = Through(in.number, member);
    f.optional_number = Through(in.optional_number, member);
    f.integer = Through(in.integer, member);
    f.flag = Through(in.flag, member);
    f.inverted = in.inverted;
    f.text = Through(in.text, member);
    f.check_text = in.check_text;
    f.choices = in.choices;
    if (in.choose) {
      f.choose = [choose = in.choose, member](Options& o, std::string_view name) {
        return choose(member(o), name);
      };
      f.chosen = [chosen = in.chosen, member](Options& o) { return chosen(member(o)); };
    }
    f.check = in.check;
    f.check_bare = in.check_bare;
    return f;
  }

  std::vector<Field> fields_;
};

// Values given over another source's (flags over an options file): the fields named in
// `given` take their value from `values` when applied; the others keep what the options
// already hold. The CLI fills it (app/option_flags.h), a workflow applies it after the file.
template <typename Options>
struct OptionOverrides {
  Options values;                  // the given fields' values (the others unused)
  std::vector<std::string> given;  // registered names, in the order given

  // Marks `name` given (once); returns `values` to set it in.
  Options& Give(const std::string& name) {
    for (const std::string& g : given)
      if (g == name) return values;
    given.push_back(name);
    return values;
  }
  bool IsGiven(std::string_view name) const {
    for (const std::string& g : given)
      if (g == name) return true;
    return false;
  }
  void ApplyTo(const OptionRegistry<Options>& fields, Options& options) const {
    for (const std::string& name : given) fields.Get(name).Assign(options, values);
  }
};

}  // namespace mannequin
