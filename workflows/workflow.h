// What every workflow shares (workflows/README.md): the files it writes, declared from its
// request so that the CLI, batch and the demo name them in one place, and where its notes and
// warnings go (the CLI prints them on stderr; batch and tests collect them).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace mannequin {

// One file (or folder) a workflow writes.
struct WorkflowOutput {
  std::string role;  // what it is, e.g. "report", "model", "data", "mannequin"
  std::string path;  // where, as the request names it
};

// The declared outputs of a request, those with an empty path (not asked for) left out.
std::vector<WorkflowOutput> NonEmptyOutputs(std::vector<WorkflowOutput> outputs);

// Where a workflow's messages for the user go. Unset sinks drop them.
struct WorkflowLog {
  // "file:line: field: what" of something read that is suspicious but usable.
  std::function<void(const std::string&)> on_warning;
  // Something the user should know about a choice made for them (a unit, a default).
  std::function<void(const std::string&)> on_note;

  void Warning(const std::string& text) const {
    if (on_warning) on_warning(text);
  }
  void Warnings(const std::vector<std::string>& texts) const {
    for (const std::string& text : texts) Warning(text);
  }
  void Note(const std::string& text) const {
    if (on_note) on_note(text);
  }
};

}  // namespace mannequin
