// Imports: search path order, modules parsed once, cycles, missing modules, module contents.
#include "helpers.h"

#include <doctest/doctest.h>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>

using namespace culture;
namespace fs = std::filesystem;

namespace {

struct TempTree {
    fs::path root;
    TempTree() {
        root = fs::temp_directory_path() /
               ("culture-imports-" + std::to_string(reinterpret_cast<std::uintptr_t>(this)));
        fs::remove_all(root);
        fs::create_directories(root / "lib");
    }
    ~TempTree() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
    void write(const std::string& relative, std::string_view text) const {
        fs::create_directories((root / relative).parent_path());
        std::ofstream(root / relative) << text;
    }
};

compiler::CompileOptions with_path(const TempTree& tree) {
    compiler::CompileOptions options = test::test_options();
    options.import_paths = {tree.root};
    options.use_stdlib = false;
    return options;
}

constexpr std::string_view kBody = R"(
feature x: int 0..9
motion M "m"
argument A "a" { fact: better(x) attacks M }
)";

} // namespace

TEST_CASE("an imported helper is visible; importing twice is harmless") {
    TempTree tree;
    tree.write("my/cmp.culture", "module my.cmp\ndef better(f: feature) = self.f > other.f\n");
    tree.write("my/all.culture", "module my.all\nimport my.cmp\n");
    const auto out = test::compile("culture t\nimport my.cmp\nimport my.all\nimport my.cmp\n" +
                                       std::string(kBody),
                                   with_path(tree));
    INFO(out.render());
    CHECK(out.ok());
}

TEST_CASE("the first folder of the search path wins") {
    TempTree first, second;
    first.write("m.culture", "module m\ndef better(f: feature) = self.f > other.f\n");
    second.write("m.culture", "module m\ndef better(f: feature) = self.f < other.f\n");
    compiler::CompileOptions options = with_path(first);
    options.import_paths.push_back(second.root);
    options.dump_ir = true;
    const auto out = test::compile("culture t\nimport m\n" + std::string(kBody), options);
    REQUIRE(out.ok());
    CHECK(out.ir_dump.find("(> self.x other.x)") != std::string::npos);
}

TEST_CASE("missing modules, cycles, wrong headers and culture items in modules") {
    TempTree tree;
    tree.write("a.culture", "module a\nimport b\n");
    tree.write("b.culture", "module b\nimport a\n");
    tree.write("c.culture", "module wrong\n");
    tree.write("d.culture", "module d\nfeature y: bool\n");
    const auto out =
        test::compile("culture t\nimport nope\nimport a\nimport c\nimport d\n" + std::string(kBody),
                      with_path(tree));
    CHECK(test::has_code(out, "E014"));
    CHECK(test::has_code(out, "E015"));
    CHECK(test::has_code(out, "E016"));
    CHECK(test::has_code(out, "E012"));
    CHECK(out.render().find("module `nope` not found") != std::string::npos);
}

TEST_CASE("the stdlib is on the default path") {
    const auto out = test::compile("culture t\nimport std.compare\nimport std.priority\n"
                                   "feature x: int 0..9\nmotion M \"m\"\n"
                                   "argument A \"a\" = ranked(x) attacks M\n"
                                   "argument B \"b\" { fact: at_least(x) attacks A }\n");
    INFO(out.render());
    CHECK(out.ok());
}

TEST_CASE("a chain of 10,000 modules each importing the next loads without deep recursion") {
    // Import loading used to recurse once per module and overflowed the stack here.
    TempTree tree;
    constexpr int kChain = 10'000;
    for (int i = 0; i < kChain; ++i) {
        const std::string text =
            i + 1 < kChain
                ? fmt::format("module m{}\nimport m{}\n", i, i + 1)
                : fmt::format("module m{}\ndef better(f: feature) = self.f > other.f\n", i);
        tree.write(fmt::format("m{}.culture", i), text);
    }
    const auto out = test::compile("culture t\nimport m0\n" + std::string(kBody), with_path(tree));
    INFO(out.render());
    CHECK(out.ok());
}

TEST_CASE("a cycle closing at the end of a long chain names every module on the way") {
    TempTree tree;
    constexpr int kChain = 50;
    for (int i = 0; i < kChain; ++i) {
        tree.write(fmt::format("m{}.culture", i),
                   fmt::format("module m{}\nimport m{}\n", i, (i + 1) % kChain));
    }
    const auto out = test::compile("culture t\nimport m0\n" + std::string(kBody), with_path(tree));
    REQUIRE(test::has_code(out, "E015"));
    const std::string text = out.render();
    CHECK(text.find("import cycle: `m0` imports itself") != std::string::npos);
    CHECK(text.find("through `import m49`") != std::string::npos);
    CHECK(text.find("through `import m1`") != std::string::npos);
}

TEST_CASE("an unused broken declaration of a module is an error there, noted at the import") {
    TempTree tree;
    tree.write("my/cmp.culture", "module my.cmp\ndef better(f: feature) = self.f > other.f\n"
                                 "def unused(n: int) = n and true\n");
    tree.write("my/all.culture", "module my.all\nimport my.cmp\n");
    const auto out =
        test::compile("culture t\nimport my.all\n" + std::string(kBody), with_path(tree));
    REQUIRE(out.diagnostics.size() == 1);
    const compiler::Diagnostic& d = out.diagnostics[0];
    CHECK(d.code == diagnostics::Code::E030);
    CHECK(out.sources.file(d.range.file).name().ends_with("cmp.culture"));
    REQUIRE(d.notes.size() == 2); // the module's own import, then the culture's that led to it
    CHECK(out.sources.file(d.notes[0].range.file).name().ends_with("all.culture"));
    CHECK(d.notes[1].range.file == 0);
}

TEST_CASE("a module file checked alone (allow_module) gives no culture, and is E010 otherwise") {
    TempTree tree;
    tree.write("my/cmp.culture", "module my.cmp\ndef better(f: feature) = self.f > other.f\n");
    const std::string module = "module my.top\nimport my.cmp\ntype T = enum { a, b }\n"
                               "def top(f: feature) = better(f) and self.f > lowest(f)\n";
    compiler::CompileOptions options = with_path(tree);
    options.allow_module = true;
    const auto alone = test::compile(module, options);
    INFO(alone.render());
    CHECK(alone.diagnostics.empty());
    CHECK_FALSE(alone.ok());
    REQUIRE(alone.module.has_value());
    CHECK(alone.module->name == "my.top");
    CHECK(alone.module->types == 1);
    CHECK(alone.module->helpers == 1);
    const auto built = test::compile(module, with_path(tree));
    CHECK_FALSE(built.module.has_value());
    CHECK(test::has_code(built, "E010"));
}
