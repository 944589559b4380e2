#include "culture/diagnostics/diagnostic.h"

namespace culture::diagnostics {

namespace {

struct CodeInfo {
    std::string_view name;
    Severity severity;
    std::string_view description;
};

constexpr CodeInfo kCodes[] = {
#define DIAGNOSTIC(code, severity, description) {#code, Severity::severity, description},
#include "diagnostics.def"
#undef DIAGNOSTIC
};

const CodeInfo& info(Code code) {
    return kCodes[static_cast<std::size_t>(code)];
}

} // namespace

std::string_view code_name(Code code) {
    return info(code).name;
}
Severity code_severity(Code code) {
    return info(code).severity;
}
std::string_view code_description(Code code) {
    return info(code).description;
}

Diagnostic& Diagnostics::report(Code code, SourceRange range, std::string message) {
    const Severity severity = code_severity(code);
    last_dropped_ = false;
    if (severity == Severity::Error) {
        if (errors_ >= max_errors_) {
            last_dropped_ = true;
            sink_ = {};
            return sink_;
        }
        ++errors_;
        if (errors_ == max_errors_) {
            list_.push_back({severity, code, std::move(message), range, {}, true});
            last_index_ = list_.size() - 1;
            list_.push_back({Severity::Error,
                             Code::E057,
                             "too many errors (" + std::to_string(max_errors_) + "); stopping",
                             range,
                             {},
                             false});
            return list_[last_index_];
        }
    }
    list_.push_back({severity, code, std::move(message), range, {}, true});
    last_index_ = list_.size() - 1;
    return list_.back();
}

Diagnostic& Diagnostics::report_unplaced(Code code, std::string message) {
    Diagnostic& d = report(code, {}, std::move(message));
    d.has_range = false;
    return d;
}

void Diagnostics::note(std::string message, SourceRange range) {
    if (last_dropped_ || list_.empty()) {
        return;
    }
    list_[last_index_].notes.push_back({std::move(message), range, true});
}

} // namespace culture::diagnostics
