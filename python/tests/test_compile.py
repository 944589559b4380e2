"""culture.compile: cultures from files and text, diagnostics as values, .cbin files."""

import pytest

import culture

SEAT_TEXT = """culture Tiny
feature age: int 0..120 cost 2
motion Seat "I should sit."
argument Older "I am older than you." {
  fact: self.age > other.age
  attacks Seat
}
agent ann { age = 70 }
agent bob { age = 20 }
"""


def test_compile_file_gives_the_culture(seat):
    assert seat.name == "seat"
    assert [f.name for f in seat.features] == ["age", "health"]
    assert [a.name for a in seat.arguments] == ["Seat", "Older", "WorseHealth"]
    assert seat.arguments[0].motion and not seat.arguments[1].motion
    assert [a.name for a in seat.agents] == ["belle", "cadence"]
    assert seat.features[1].kind == "enum" and "serious" in seat.features[1].values


def test_compile_text_and_expansion():
    c = culture.compile(SEAT_TEXT)
    assert c.name == "Tiny"
    # A motion gives H.pro, H.opp; any other argument H.pro, H.opp, F.pro, F.opp.
    assert c.node_names == ["Seat.H.pro", "Seat.H.opp", "Older.H.pro", "Older.H.opp",
                            "Older.F.pro", "Older.F.opp"]
    nodes = c.nodes
    assert list(nodes.argument) == [0, 0, 1, 1, 1, 1]
    assert list(nodes.fact) == [False, False, False, False, True, True]
    assert list(nodes.role) == [0, 1, 0, 1, 0, 1]
    assert c.node_attacks.shape[1] == 2 and c.node_attacks.dtype.name == "uint32"
    assert (c.attacks == [[1, 0]]).all()
    assert c.export("i23").startswith("p af 6\n")


def test_errors_raise_compile_error_with_every_diagnostic():
    text = SEAT_TEXT.replace("self.age > other.age", "self.agee > other.age").replace(
        "bob { age = 20 }", "bob { height = 20 }")
    with pytest.raises(culture.CompileError) as caught:
        culture.compile(text, name="broken.culture")
    error = caught.value
    assert len(error.errors) >= 2  # both unknown features, not only the first
    first = error.errors[0]
    assert first.code.startswith("E") and first.file == "broken.culture"
    assert first.line == 5 and first.column > 1
    assert "agee" in first.message
    assert "broken.culture:5:" in str(error)


def test_a_missing_file_is_a_compile_error(tmp_path):
    with pytest.raises(culture.CompileError) as caught:
        culture.compile(tmp_path / "absent.culture")
    assert caught.value.errors[0].code == "E006"


def test_warnings_are_returned_not_printed(capfd):
    text = SEAT_TEXT + "\nargument Unused \"Nobody attacks with me.\" { fact: true }\n"
    c = culture.compile(text)
    out, err = capfd.readouterr()
    assert out == "" and err == ""
    assert c.warnings and all(w.severity == "warning" for w in c.warnings)
    assert all(w.code.startswith("W") for w in c.warnings)


def test_include_folders_resolve_imports(tmp_path):
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "ages.culture").write_text(
        "module lib.ages\ndef older(a: int, b: int) = a > b\n")
    lines = SEAT_TEXT.replace("self.age > other.age", "older(self.age, other.age)").split("\n")
    text = "\n".join([lines[0], "import lib.ages"] + lines[1:])
    with pytest.raises(culture.CompileError):
        culture.compile(text)
    assert culture.compile(text, include=[tmp_path]).name == "Tiny"


def test_cbin_files_load(tmp_path, cli, examples):
    out = tmp_path / "seat.cbin"
    cli("build", examples / "seat.culture", "-o", out)
    loaded = culture.compile(out)
    assert loaded.node_names == culture.compile(examples / "seat.culture").node_names
    (tmp_path / "bad.cbin").write_bytes(out.read_bytes()[:40])
    with pytest.raises(culture.CompileError):
        culture.compile(tmp_path / "bad.cbin")
