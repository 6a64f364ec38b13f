#include "io/model/joint_angle_history_file.h"

#include <cstdio>

#include "io/atomic_file.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

constexpr std::string_view kHeader = "dofs:";
constexpr std::string_view kRateHeader = "rate:";

// "# rate: 100" or "# rate: 100 Hz": steps per second, finite and > 0.
double ParseRateHeader(TextReader& in, std::string_view value) {
  auto tokens = SplitWhitespace(value);
  if (tokens.size() == 2 && (tokens[1] == "Hz" || tokens[1] == "hz")) tokens.pop_back();
  if (tokens.size() != 1) in.Fail("# rate", "expected '# rate: R' (steps per second, Hz)");
  const double rate = in.ParseDouble(tokens[0], "# rate");
  if (!(rate > 0)) in.Fail("# rate", "the rate must be above 0 Hz");
  return rate;
}

std::string_view StripComment(std::string_view line) {
  const auto hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

std::string ColumnField(int column, const DhModel* model) {
  std::string field = "column " + std::to_string(column + 1);
  if (model != nullptr && column < model->DofCount()) {
    field += " (" + model->dofs[column].name + ")";
  }
  return field;
}

}  // namespace

JointAngleHistory ParseJointAngleHistory(const std::string& name, const std::string& text,
                                         const DhModel* model) {
  TextReader in = TextReader::FromString(name, text);
  JointAngleHistory history;
  if (model != nullptr) history.dof_count = model->DofCount();
  bool header_seen = false;
  int steps = 0;
  while (in.NextLine()) {
    const std::string_view line = in.line();
    const auto first = line.find_first_not_of(" \t\r\f\v");
    if (first == std::string_view::npos) continue;
    if (line[first] == '#') {
      // The `# dofs:` header counts only before the first time step.
      std::string_view rest = line.substr(first + 1);
      const auto start = rest.find_first_not_of(" \t");
      if (start == std::string_view::npos) continue;
      rest = rest.substr(start);
      if (rest.substr(0, kRateHeader.size()) == kRateHeader) {
        if (history.rate_hz > 0) in.Fail("# rate", "a second '# rate:' header");
        history.rate_hz = ParseRateHeader(in, rest.substr(kRateHeader.size()));
        continue;
      }
      if (rest.substr(0, kHeader.size()) != kHeader) continue;
      if (steps > 0) in.Fail("# dofs", "the '# dofs:' header must come before the first step");
      if (header_seen) in.Fail("# dofs", "a second '# dofs:' header");
      header_seen = true;
      for (auto token : SplitWhitespace(rest.substr(kHeader.size()))) {
        history.dof_names.emplace_back(token);
      }
      if (history.dof_names.empty()) in.Fail("# dofs", "the '# dofs:' header names no DOFs");
      if (model != nullptr) {
        const int n = static_cast<int>(history.dof_names.size());
        for (int i = 0; i < std::min(n, model->DofCount()); ++i) {
          if (history.dof_names[i] != model->dofs[i].name) {
            in.Fail("# dofs column " + std::to_string(i + 1),
                    "header names '" + history.dof_names[i] + "' but DOF " + std::to_string(i + 1) +
                        " of the model is '" + model->dofs[i].name +
                        "' (columns must follow the model's DOF order)");
          }
        }
        if (n != model->DofCount()) {
          in.Fail("# dofs", "header names " + std::to_string(n) + " DOFs, the model has " +
                                std::to_string(model->DofCount()));
        }
      } else {
        history.dof_count = static_cast<int>(history.dof_names.size());
      }
      continue;
    }
    const auto tokens = SplitWhitespace(StripComment(line));
    if (tokens.empty()) continue;
    if (history.dof_count == 0) history.dof_count = static_cast<int>(tokens.size());
    if (tokens.size() != static_cast<std::size_t>(history.dof_count)) {
      in.Fail("time step " + std::to_string(steps + 1),
              "expected " + std::to_string(history.dof_count) + " values (one per DOF" +
                  (model != nullptr ? " of model '" + model->name + "'" : std::string()) +
                  "), got " + std::to_string(tokens.size()));
    }
    for (int c = 0; c < history.dof_count; ++c) {
      history.values.push_back(in.ParseDouble(tokens[c], ColumnField(c, model)));
    }
    ++steps;
  }
  if (steps == 0) {
    throw Error(ErrorLocation{name, std::max(in.line_number(), 1), "time step 1"},
                "no time steps (empty joint-angle history)");
  }
  return history;
}

JointAngleHistory ReadJointAngleHistory(const std::string& path, const DhModel& model) {
  return ParseJointAngleHistory(path, ReadTextFile(path), &model);
}

std::string FormatJointAngleHistory(const JointAngleHistory& history, const std::string& comment) {
  std::string out;
  if (history.rate_hz > 0) {
    char rate[48];
    std::snprintf(rate, sizeof rate, "# rate: %.9g Hz\n", history.rate_hz);
    out += rate;
  }
  if (!history.dof_names.empty()) {
    out += "# dofs:";
    for (const auto& n : history.dof_names) out += " " + n;
    out += "\n";
  }
  std::size_t start = 0;
  while (!comment.empty() && start <= comment.size()) {
    const auto end = comment.find('\n', start);
    out += "# " + comment.substr(start, end == std::string::npos ? end : end - start) + "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  char buffer[32];
  for (int s = 0; s < history.StepCount(); ++s) {
    const double* q = history.Step(s);
    for (int i = 0; i < history.dof_count; ++i) {
      std::snprintf(buffer, sizeof buffer, "%s%.9f", i ? " " : "", q[i] == 0.0 ? 0.0 : q[i]);
      out += buffer;
    }
    out += "\n";
  }
  return out;
}

void WriteJointAngleHistory(const std::string& path, const JointAngleHistory& history,
                            const std::string& comment) {
  WriteStringAtomically(path, FormatJointAngleHistory(history, comment));
}

}  // namespace mannequin
