#!/bin/sh
# Drives `culture repl` under a real terminal (tmux): tab completion of commands and names,
# line editing (Ctrl-A to the start of the line), history (Up), Ctrl-C and an error that do not
# end the session, and `quit`. Usage: tmux_test.sh CULTURE_BINARY CULTURE_FILE
set -eu
binary=$1
culture=$2
socket="culture-repl-test-$$"
home=$(mktemp -d)
session=repl
cleanup() {
    tmux -L "$socket" kill-server 2>/dev/null || true
    rm -f "${TMUX_TMPDIR:-/tmp}/tmux-$(id -u)/$socket"
    rm -rf "$home"
}
trap cleanup EXIT

fail() {
    echo "FAIL: $1"
    echo "---- screen ----"
    tmux -L "$socket" capture-pane -p -t "$session" 2>/dev/null || true
    exit 1
}

# Waits (up to 10 s) until the screen shows the text.
expect() {
    i=0
    while [ $i -lt 100 ]; do
        if tmux -L "$socket" capture-pane -p -t "$session" | grep -F -q -- "$1"; then
            return 0
        fi
        sleep 0.1
        i=$((i + 1))
    done
    fail "the screen never showed: $1"
}

# Counts the screen lines containing the text.
count() {
    tmux -L "$socket" capture-pane -p -t "$session" | grep -F -c -- "$1" || true
}

tmux -L "$socket" -f /dev/null new-session -d -s "$session" -x 160 -y 50 \
    "HOME='$home' TERM=xterm '$binary' repl '$culture'; echo REPL-EXITED; sleep 30"
expect "seat>"

# Completing a command name: "feat" + Tab gives "features".
tmux -L "$socket" send-keys -t "$session" "feat" Tab
expect "seat> features"
tmux -L "$socket" send-keys -t "$session" Enter
expect "one of healthy, minor, chronic, serious"

# Completing an argument name then an agent name.
tmux -L "$socket" send-keys -t "$session" "hyp Ol" Tab
expect "seat> hyp Older"
tmux -L "$socket" send-keys -t "$session" "be" Tab
expect "seat> hyp Older belle"
tmux -L "$socket" send-keys -t "$session" Enter
expect "yes: belle may raise Older.H"

# Line editing: type the end of a line, go to its start with Ctrl-A, type the beginning.
tmux -L "$socket" send-keys -t "$session" "act Older belle cadence"
tmux -L "$socket" send-keys -t "$session" C-a "f"
tmux -L "$socket" send-keys -t "$session" Enter
expect "Older.F for belle against cadence: holds"

# History: Up recalls the last line.
tmux -L "$socket" send-keys -t "$session" Up Enter
i=0
while [ "$(count 'Older.F for belle against cadence: holds')" -lt 2 ]; do
    i=$((i + 1))
    [ $i -lt 100 ] || fail "Up + Enter did not run the last line again"
    sleep 0.1
done

# Completing a node name in a dialogue; the prompt shows whose turn it is.
tmux -L "$socket" send-keys -t "$session" "start cadence belle budget 10" Enter
expect "seat[cadence vs belle, belle to move]>"
tmux -L "$socket" send-keys -t "$session" "move Older.H.o" Tab
expect "move Older.H.opp"
tmux -L "$socket" send-keys -t "$session" Enter
expect "Belle: I may be older than you; my age is 60 years."

# Ctrl-C does not end the session.
tmux -L "$socket" send-keys -t "$session" C-c
sleep 0.2
tmux -L "$socket" send-keys -t "$session" "info" Enter
expect "accounting per_argument"

# A bad command is an error, not the end.
tmux -L "$socket" send-keys -t "$session" "bogus" Enter
expect "error: unknown command 'bogus'"
tmux -L "$socket" send-keys -t "$session" "quit" Enter
expect "REPL-EXITED"
echo "tmux REPL test passed"
