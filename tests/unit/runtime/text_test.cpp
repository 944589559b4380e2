#include "culture/base/text.h"

#include <doctest/doctest.h>

using namespace culture;

TEST_CASE("utf8_sequence_length accepts exactly RFC 3629's well-formed sequences") {
    auto length = [](std::string_view s) { return base::utf8_sequence_length(s, 0); };
    CHECK(length("a") == 1);
    CHECK(length("\xc3\xa9") == 2);         // é
    CHECK(length("\xe2\x82\xac") == 3);     // €
    CHECK(length("\xf0\x9f\x99\x82") == 4); // U+1F642
    CHECK(length("\xf4\x8f\xbf\xbf") == 4); // U+10FFFF, the last code point
    CHECK(length("\x80") == 0);             // a lone continuation byte
    CHECK(length("\xc0\xaf") == 0);         // overlong '/'
    CHECK(length("\xe0\x80\xaf") == 0);     // overlong, three bytes
    CHECK(length("\xed\xa0\x80") == 0);     // a UTF-16 surrogate
    CHECK(length("\xf4\x90\x80\x80") == 0); // past U+10FFFF
    CHECK(length("\xe2\x82") == 0);         // truncated
    CHECK(length("\xc3(") == 0);            // bad continuation
    CHECK(length("\xff") == 0);
}

TEST_CASE("find_text_problem names the first invalid byte or control character") {
    CHECK_FALSE(base::find_text_problem("caf\xc3\xa9 \t ok"));
    auto p = base::find_text_problem("ab\x1b[31m");
    REQUIRE(p);
    CHECK(p->offset == 2);
    CHECK(base::describe(*p) == "control character U+001B");
    p = base::find_text_problem("x\xc2\x9b");
    REQUIRE(p);
    CHECK(base::describe(*p) == "control character U+009B");
    p = base::find_text_problem("x\xe2\x80\xaey"); // right-to-left override
    REQUIRE(p);
    CHECK(p->value == 0x202e);
    p = base::find_text_problem("ok\xff");
    REQUIRE(p);
    CHECK(base::describe(*p) == "invalid UTF-8 (byte 0xFF)");
    CHECK(base::find_text_problem(std::string_view("a\0b", 3)));
    CHECK(base::find_text_problem("line\nnext"));
    CHECK_FALSE(base::find_text_problem("line\nnext", /*allow_newline=*/true));
}

TEST_CASE("printable keeps UTF-8 and replaces what could drive a terminal") {
    CHECK(base::printable("caf\xc3\xa9\tok") == "caf\xc3\xa9\tok");
    CHECK(base::printable("\x1b[2Jx\x7f\xc2\x9b\xff") == "?[2Jx???");
    CHECK(base::printable(std::string_view("a\0b", 3)) == "a?b");
    CHECK(base::printable("a\nb") == "a?b");
    CHECK(base::printable("a\nb", /*allow_newline=*/true) == "a\nb");
}

TEST_CASE("markdown_text: user text shows as written in summary.md") {
    // The issue's payloads: inline HTML and a comment that would swallow the page, a newline
    // that would end the title line, Markdown syntax in a file name.
    CHECK(base::markdown_text("examples/boat.culture") == "examples/boat.culture");
    CHECK(base::markdown_text("<!--<script>") == "\\<\\!--\\<script\\>");
    CHECK(base::markdown_text("a\nb.culture") == "a?b.culture");
    CHECK(base::markdown_text("*x* | [a](b) `c` #d _e_ &amp;") ==
          "\\*x\\* \\| \\[a\\]\\(b\\) \\`c\\` \\#d \\_e\\_ \\&amp;");
    CHECK(base::markdown_text("back\\slash") == "back\\\\slash");
    CHECK(base::markdown_text("caf\xc3\xa9 \x1b[31m") == "caf\xc3\xa9 ?\\[31m");
}

TEST_CASE("script_json: JSON that cannot end or comment out a <script> element") {
    CHECK(base::script_json(R"({"a":"</script><!--<script>&"})") ==
          R"({"a":"\u003c/script\u003e\u003c!--\u003cscript\u003e\u0026"})");
    // U+2028 and U+2029 (E2 80 A8 / A9) become escapes; other characters from E2 80 stay.
    CHECK(base::script_json("\"\xe2\x80\xa8|\xe2\x80\xa9|\xe2\x80\x94\"") ==
          "\"\\u2028|\\u2029|\xe2\x80\x94\"");
    CHECK(base::script_json("[1,2,{\"k\":true}]") == "[1,2,{\"k\":true}]");
}

TEST_CASE("clip_text: at most N characters, the last an ellipsis, cut between characters") {
    CHECK(base::clip_text("short", 5) == "short");
    CHECK(base::clip_text("longer", 5) == "long\xe2\x80\xa6");
    CHECK(base::clip_text("", 3).empty());
    // é is two bytes, one character: the cut never splits it.
    CHECK(base::clip_text("\xc3\xa9\xc3\xa9\xc3\xa9", 3) == "\xc3\xa9\xc3\xa9\xc3\xa9");
    CHECK(base::clip_text("\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9", 3) == "\xc3\xa9\xc3\xa9\xe2\x80\xa6");
    const std::string million(1 << 20, 'a');
    const std::string clipped = base::clip_text(million);
    CHECK(clipped == std::string(base::kMaxShownChars - 1, 'a') + "\xe2\x80\xa6");
}
