#!/bin/sh
# A stand-in for the program `hexproof survey` runs per mesh (HEXPROOF_SURVEY_EXE): called as
# `survey_child.sh analyze MESH ...`, it crashes (SIGSEGV) on a mesh whose name holds "crash",
# hangs on one whose name holds "hang" (a sleeping grandchild too, which the timeout must kill
# with the whole process group), and otherwise runs the real hexproof ($HEXPROOF_STANDIN_REAL),
# after sleeping $HEXPROOF_STANDIN_DELAY seconds when that is set (a survey slow enough to kill).
case "$2" in
  *crash*) kill -SEGV $$ ;;
  *hang*) sleep 300 & wait ;;
esac
if [ -n "${HEXPROOF_STANDIN_DELAY:-}" ]; then sleep "$HEXPROOF_STANDIN_DELAY"; fi
exec "$HEXPROOF_STANDIN_REAL" "$@"
