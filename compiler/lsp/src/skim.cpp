#include "skim.h"

#include <cstring>

namespace culture::lsp {

namespace {

// Walks JSON text without building anything; strings are skipped with memchr. Any surprise sets
// failed(), after which every answer is "not sure".
class Skimmer {
  public:
    explicit Skimmer(std::string_view text) : t_(text) {}

    bool failed() const { return failed_; }
    bool at_end() {
        space();
        return i_ == t_.size();
    }
    bool eat(char c) {
        space();
        if (i_ < t_.size() && t_[i_] == c) {
            ++i_;
            return true;
        }
        return false;
    }
    // A string's raw content (between its quotes, escapes not decoded).
    std::string_view string() {
        space();
        if (i_ >= t_.size() || t_[i_] != '"') {
            return fail();
        }
        const std::size_t start = ++i_;
        for (;;) {
            const void* hit = std::memchr(t_.data() + i_, '"', t_.size() - i_);
            if (hit == nullptr) {
                return fail();
            }
            const auto quote = static_cast<std::size_t>(static_cast<const char*>(hit) - t_.data());
            std::size_t backslashes = 0;
            while (quote - backslashes > start && t_[quote - backslashes - 1] == '\\') {
                ++backslashes;
            }
            i_ = quote + 1;
            if (backslashes % 2 == 0) {
                return t_.substr(start, quote - start);
            }
        }
    }
    // Calls `member(key)` for each member of an object; `member` reads the value.
    template <class Member> void object(Member&& member) {
        if (!eat('{')) {
            fail();
            return;
        }
        if (eat('}')) {
            return;
        }
        do {
            const std::string_view key = string();
            if (failed_ || !eat(':')) {
                fail();
                return;
            }
            member(key);
            if (failed_) {
                return;
            }
        } while (eat(','));
        if (!eat('}')) {
            fail();
        }
    }
    template <class Element> void array(Element&& element) {
        if (!eat('[')) {
            fail();
            return;
        }
        if (eat(']')) {
            return;
        }
        do {
            element();
            if (failed_) {
                return;
            }
        } while (eat(','));
        if (!eat(']')) {
            fail();
        }
    }
    void skip(int depth = 0) {
        space();
        if (depth > kMaxDepth || i_ >= t_.size()) {
            fail();
            return;
        }
        const char c = t_[i_];
        if (c == '"') {
            string();
        } else if (c == '{') {
            object([&](std::string_view) { skip(depth + 1); });
        } else if (c == '[') {
            array([&] { skip(depth + 1); });
        } else { // a number, true, false or null: up to the next delimiter
            const std::size_t start = i_;
            while (i_ < t_.size() && std::strchr(",}] \t\r\n", t_[i_]) == nullptr) {
                ++i_;
            }
            if (i_ == start) {
                fail();
            }
        }
    }

  private:
    static constexpr int kMaxDepth = 32;
    std::string_view fail() {
        failed_ = true;
        i_ = t_.size();
        return {};
    }
    void space() {
        while (i_ < t_.size() &&
               (t_[i_] == ' ' || t_[i_] == '\t' || t_[i_] == '\n' || t_[i_] == '\r')) {
            ++i_;
        }
    }

    std::string_view t_;
    std::size_t i_ = 0;
    bool failed_ = false;
};

} // namespace

std::optional<ChangeSkim> skim_change(std::string_view body) {
    Skimmer s(body);
    bool is_change = false, has_id = false, has_uri = false;
    std::size_t changes = 0;
    ChangeSkim out;
    s.object([&](std::string_view key) {
        if (key == "method") {
            is_change = s.string() == "textDocument/didChange";
        } else if (key == "id") {
            has_id = true;
            s.skip();
        } else if (key == "params") {
            s.object([&](std::string_view p) {
                if (p == "textDocument") {
                    s.object([&](std::string_view d) {
                        if (d == "uri") {
                            const std::string_view uri = s.string();
                            has_uri = uri.find('\\') == std::string_view::npos;
                            out.uri = std::string(uri);
                        } else {
                            s.skip();
                        }
                    });
                } else if (p == "contentChanges") {
                    s.array([&] {
                        ++changes;
                        s.object([&](std::string_view c) {
                            out.full_text = out.full_text && c != "range";
                            s.skip();
                        });
                    });
                } else {
                    s.skip();
                }
            });
        } else {
            s.skip();
        }
    });
    if (s.failed() || !s.at_end() || !is_change || has_id || !has_uri || changes == 0) {
        return std::nullopt;
    }
    return out;
}

bool supersedes(std::string_view later, std::string_view earlier) {
    const std::optional<ChangeSkim> l = skim_change(later);
    if (!l || !l->full_text) {
        return false;
    }
    const std::optional<ChangeSkim> e = skim_change(earlier);
    return e && e->uri == l->uri;
}

} // namespace culture::lsp
