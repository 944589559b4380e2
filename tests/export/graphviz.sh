#!/bin/sh
# `culture export --format dot|svg|png [--expanded]` (ctest export/graphviz): the drawing of
# the culture (structure checked against the JSON export) or of its expanded framework (the
# motion, hypotheses, facts and both roles drawn apart), rendered by Graphviz; a failed render
# is an error, never a success. Usage: graphviz.sh CULTURE_BINARY SOURCE_DIR WORK_DIR
set -eu
culture=$1
src=$2
work=$3
. "$(dirname "$0")/../support/testlib.sh"

# The default drawing is the culture itself: one node per argument (and the legend), one edge
# per attack of the base culture, every sentence whole with its cost, the motion marked.
python=${CULTURE_PYTHON:-python3}
structure() { # CULTURE DOT_FILE NODES|ARGUMENTS: node and edge counts, labels, from the JSON export
  "$culture" export "$1" --format json | "$python" -c '
import json, re, sys
c = json.load(sys.stdin)
dot = open(sys.argv[1]).read()
flat = dot.replace("\\n", " ")  # a wrapped label, unwrapped
nodes = re.findall(r"^  (\"[^\"]*\") \[label=", dot, re.M)
edges = re.findall(r"^  \"[^\"]*\" -> \"[^\"]*\";$", dot, re.M)
expanded = sys.argv[2] == "nodes"
want_nodes = len(c["nodes"]) if expanded else len(c["arguments"])
want_edges = len(c["node_attacks"]) if expanded else len(c["attacks"])
assert len(nodes) == want_nodes, (len(nodes), want_nodes)
assert len(edges) == want_edges, (len(edges), want_edges)
assert "cluster_legend" in dot, "no legend"
assert "..." not in dot, "a truncated label"
for a in c["arguments"]:
    if not expanded:
        assert a["sentence"] in flat, a["sentence"]
        cost = "cost 0" if a.get("motion") else "cost %d" % a.get("fact_cost", 0)
        assert ("%s (%s)" % (a["name"], cost)) in flat or "hypothesis cost" in flat, a["name"]
assert ("MOTION " in dot) != expanded, "the motion is marked"
' "$2" "$3" || fail "$1: the drawing ($3) is not the one expected"
}
"$culture" export "$src/examples/seat.culture" --format dot -o "$work/seat.dot"
structure "$src/examples/seat.culture" "$work/seat.dot" arguments
"$culture" export "$src/examples/boat.culture" --format dot -o "$work/boat.dot"
structure "$src/examples/boat.culture" "$work/boat.dot" arguments
# --expanded: every node, hypothesis nodes with the hypothesis sentence.
"$culture" export "$src/examples/seat.culture" --format dot --expanded -o "$work/seat-x.dot"
structure "$src/examples/seat.culture" "$work/seat-x.dot" nodes
grep -q '"3: Older.H.pro (cost 2)\\nI may be older than you."' "$work/seat-x.dot" \
  || fail "hypothesis nodes carry the hypothesis sentence"
grep -q '"5: Older.F.pro (cost 2)\\nI am older than you."' "$work/seat-x.dot" \
  || fail "fact nodes carry the sentence"
status=0
"$culture" export "$src/examples/seat.culture" --format i23 --expanded 2>"$work/err.txt" || status=$?
[ "$status" -eq 2 ] && grep -q "expanded draws the expanded framework" "$work/err.txt" \
  || fail "--expanded with a format that draws nothing is a usage error"

"$culture" export "$src/examples/seat.culture" --format svg -o "$work/seat.svg"
grep -q "<svg" "$work/seat.svg" || fail "no SVG written"
grep -q "MOTION Seat (cost 0)" "$work/seat.svg" || fail "the motion is marked"
grep -q "I am older than you." "$work/seat.svg" || fail "node labels carry sentences"
grep -q "legend" "$work/seat.svg" || fail "the drawing has a legend"
"$culture" export "$src/examples/seat.culture" --format svg --expanded -o "$work/seat-x.svg"
grep -q "1: Seat.H.pro" "$work/seat-x.svg" || fail "expanded node labels carry ids and names"
grep -q 'stroke-dasharray' "$work/seat-x.svg" || fail "hypotheses are dashed"
grep -q '#c6dbef' "$work/seat-x.svg" || fail "the proponent's facts and motion are filled blue"
grep -q '#fdd0a2' "$work/seat-x.svg" || fail "the opponent's facts and motion are filled orange"
"$culture" export "$src/examples/boat.culture" --format png -o "$work/boat.png"
head -c 4 "$work/boat.png" | od -c | grep -q "P   N   G" || fail "no PNG written"
"$culture" export "$src/examples/seat.culture" --format svg > "$work/stdout.svg"
grep -q "<svg" "$work/stdout.svg" || fail "SVG to standard output"
status=0
"$culture" export "$src/examples/seat.culture" --format svg -o "$work/missing/x.svg" \
  2> "$work/err.txt" || status=$?
[ "$status" -eq 2 ] && grep -q "failed to write" "$work/err.txt" || fail "an unwritable output"
# A framework too large to draw is refused before Graphviz runs (it took minutes on a few
# hundred dense attacks): `attacks below` on 20 arguments is 836 expanded attacks.
{
  echo 'culture dense'
  echo 'feature x: int 0..9'
  echo 'motion A0 "m"'
  for i in $(seq 1 19); do echo "argument A$i \"a\" { fact: self.x > other.x attacks below }"; done
} > "$work/dense.culture"
status=0
"$culture" export "$work/dense.culture" --format svg --expanded -o "$work/dense.svg" \
  2> "$work/err.txt" || status=$?
[ "$status" -eq 1 ] || fail "a framework too large to draw exits 1 (got $status)"
grep -q "expanded framework has 78 nodes and 836 attacks, more than --format svg draws (at most 1000 nodes and 500 attacks" \
  "$work/err.txt" || fail "the refusal names the size and the limit: $(cat "$work/err.txt")"
[ ! -e "$work/dense.svg" ] || fail "nothing is written when the drawing is refused"
echo ok
