#pragma once
// Diagnostics are values: each pass appends to a Diagnostics list and keeps going, so that one
// run reports every error it can find. The codes are listed once in compiler/diagnostics.def.

#include "culture/diagnostics/source.h"

#include <string>
#include <string_view>
#include <vector>

namespace culture::diagnostics {

enum class Severity : std::uint8_t { Error, Warning, Note };

enum class Code : std::uint16_t {
#define DIAGNOSTIC(code, severity, description) code,
#include "diagnostics.def"
#undef DIAGNOSTIC
};

// "E021", its severity and its one-line description, from diagnostics.def.
std::string_view code_name(Code code);
Severity code_severity(Code code);
std::string_view code_description(Code code);

// A secondary place related to a diagnostic ("first declared here").
struct Note {
    std::string message;
    SourceRange range;
    bool has_range = true;
};

struct Diagnostic {
    Severity severity = Severity::Error;
    Code code = Code::E001; // code_name(code) is "E021"
    std::string message;
    SourceRange range;
    std::vector<Note> notes;
    bool has_range = true; // false for whole-run problems (file cannot be read)
};

// Collects diagnostics; stops accepting errors beyond a limit so that garbage input cannot
// produce megabytes of output (the limit itself is reported once, as E057).
class Diagnostics {
  public:
    explicit Diagnostics(std::size_t max_errors = 100) : max_errors_(max_errors) {}
    Diagnostic& report(Code code, SourceRange range, std::string message);
    Diagnostic& report_unplaced(Code code, std::string message);
    void note(std::string message, SourceRange range);
    std::size_t error_count() const { return errors_; }
    bool has_errors() const { return errors_ > 0; }
    bool saturated() const { return errors_ >= max_errors_; }
    const std::vector<Diagnostic>& all() const { return list_; }
    std::vector<Diagnostic> take() { return std::move(list_); }

  private:
    std::vector<Diagnostic> list_;
    Diagnostic sink_; // receives reports beyond the limit
    std::size_t errors_ = 0;
    std::size_t max_errors_;
    bool last_dropped_ = false;
    // Where note() attaches: the last diagnostic reported, which is not the list's last
    // element once the E057 notice follows it.
    std::size_t last_index_ = 0;
};

// `file:line:col: error[E021]: message`, the source line, a caret underline, then the notes.
std::string render(const Diagnostic& diagnostic, const SourceManager& sources, bool color);
std::string render_all(const std::vector<Diagnostic>& diagnostics, const SourceManager& sources,
                       bool color);

} // namespace culture::diagnostics
