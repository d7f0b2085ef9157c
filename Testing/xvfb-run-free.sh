#!/usr/bin/env bash
# xvfb-run-free.sh — run a command under its own Xvfb, like `xvfb-run -a`, but
# let the X server choose a free display itself (Xvfb -displayfd) instead of
# probing for one: two runs starting at the same moment (parallel ctest, or
# other users of the machine) cannot pick the same display.
#
#   xvfb-run-free.sh [-a] [-s "SERVER ARGS"] COMMAND [ARGS...]
#
# -a is accepted for compatibility (a free display is always chosen).
set -euo pipefail

server_args="-screen 0 1280x1024x24"
while [ $# -gt 0 ]; do
  case "$1" in
    -a) shift ;;
    -s) server_args="$2"; shift 2 ;;
    --) shift; break ;;
    *) break ;;
  esac
done
[ $# -gt 0 ] || { echo "xvfb-run-free.sh: no command given" >&2; exit 2; }

fifo_dir="$(mktemp -d)"
trap 'kill "${xvfb_pid:-0}" 2>/dev/null || true; wait "${xvfb_pid:-0}" 2>/dev/null || true; rm -rf "$fifo_dir"' EXIT

# start_xvfb [:N]: Xvfb on the display given, or on one it chooses (the
# lowest free one) when none is.
start_xvfb() {
  rm -f "$fifo_dir/display"
  mkfifo "$fifo_dir/display"
  # shellcheck disable=SC2086  # the server arguments are words on purpose
  Xvfb ${1:-} -displayfd 3 -nolisten tcp $server_args 3>"$fifo_dir/display" 2>"$fifo_dir/xvfb.log" &
  xvfb_pid=$!
  if ! read -r -t 30 display < "$fifo_dir/display"; then
    wait "$xvfb_pid" 2>/dev/null || true
    return 1
  fi
  export DISPLAY=":$display"
}

# The command runs with its stderr copied aside. When it dies on "bad X
# server connection" (seen on this shared machine while other sessions' X
# servers come and go), the server is started afresh and the command run once
# more; any other failure is the command's own.
start_xvfb || { echo "xvfb-run-free.sh: Xvfb did not start: $(cat "$fifo_dir/xvfb.log")" >&2; exit 1; }
set +e
"$@" 2> >(tee "$fifo_dir/stderr" >&2)
status=$?
set -e
if [ "$status" -ne 0 ] && grep -q "bad X server connection" "$fifo_dir/stderr" 2>/dev/null; then
  echo "xvfb-run-free.sh: lost the X server on $DISPLAY; starting a new one and running again" >&2
  kill "$xvfb_pid" 2>/dev/null || true
  wait "$xvfb_pid" 2>/dev/null || true
  # Not the lowest free display again (the same one failed twice in a row
  # once, 2026-12-24): a random one from :100 to :999, a few tries.
  restarted=0
  for _ in 1 2 3 4 5; do
    if start_xvfb ":$((RANDOM % 900 + 100))"; then
      restarted=1
      break
    fi
  done
  [ "$restarted" -eq 1 ] || { echo "xvfb-run-free.sh: no new Xvfb started: $(cat "$fifo_dir/xvfb.log")" >&2; exit 1; }
  echo "xvfb-run-free.sh: running again on $DISPLAY" >&2
  "$@"
  exit $?
fi
exit "$status"
