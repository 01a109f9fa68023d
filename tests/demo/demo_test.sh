#!/usr/bin/env bash
# The chess-room demo's tests (label demo), one per mode:
#   demo_test.sh offscreen  CHESS_ROOM PNG_CHECK OUT_DIR
#   demo_test.sh bad-option CHESS_ROOM
#   demo_test.sh help       PROGRAM...   (every example: --help exits 0 with its usage)
#   demo_test.sh misuse     PROGRAM...   (every example: a bad command line exits 2 with its usage)
#   demo_test.sh host       HOST_SHADER PNG_CHECK OUT_DIR
#   demo_test.sh viewer     CHESS_VIEWER|"" PNG_CHECK OUT_DIR
# Exit 77 is a skip (ctest SKIP_RETURN_CODE), with the reason printed;
# under CI=true a missing SDL2 or xvfb-run fails instead, since the quick
# start installs them there.
set -uo pipefail
mode=$1

skip() {
  if [[ ${CI:-} == true ]]; then
    echo "FAIL (CI=true, so this must run): $*"
    exit 1
  fi
  echo "SKIP: $*"
  exit 77
}

# check FILE MIN_COLOURS [W H]: the picture exists and is not blank.
check() { "$png_check" "$@" || { echo "FAIL: $1"; exit 1; }; }

case $mode in
offscreen)
  chess_room=$2 png_check=$3 out=$4
  rm -rf "$out"
  "$chess_room" --size 160x120 --frames 3 --out "$out" || { echo "FAIL: chess_room exited $?"; exit 1; }
  for i in 000 001 002; do check "$out/frame_$i.png" 500 160 120; done
  check "$out/contact_sheet.png" 500
  check "$out/local_vs_infinite.png" 500 324 120   # two panels, a 4-pixel gap
  check "$out/shadows.png" 500 488 120             # three panels
  check "$out/one_probe_vs_blended.png" 500 324 120  # two panels: the room's probe alone, then blended
  check "$out/realtime_probe.png" 500 324 120        # two panels: the static probe, then the realtime one
  check "$out/lit_bake.png" 500 324 120              # two panels: the realtime probe unlit, then lit
  check "$out/glass.png" 500 652 120                 # four: one interface, the sphere model, back faces, + dispersion
  # The realtime probe adds the pawn's reflection and leaves the rest of the
  # floor as the static probe has it: a few hundredths of the picture differ.
  "$png_check" --panels-differ "$out/realtime_probe.png" 4 0.3 3 || { echo "FAIL: realtime_probe.png"; exit 1; }
  # Without it (the control): the same first frame, less that reflection,
  # and no realtime comparison.
  said=$("$chess_room" --size 160x120 --frames 1 --no-realtime-probe --out "$out/static") ||
    { echo "FAIL: chess_room --no-realtime-probe exited $?"; exit 1; }
  grep -q "no realtime probe" <<<"$said" || { echo "FAIL: chess_room --no-realtime-probe did not say so"; exit 1; }
  check "$out/static/frame_000.png" 500 160 120
  [[ ! -e $out/static/realtime_probe.png ]] || { echo "FAIL: realtime_probe.png written without a realtime probe"; exit 1; }
  "$png_check" --differ "$out/frame_000.png" "$out/static/frame_000.png" 0.3 3 ||
    { echo "FAIL: the realtime probe's frame against the static probe's"; exit 1; }
  # The queen close up: two interfaces, out through her back faces, bend
  # what she shows (9.5% of the panel here), and differently from the
  # sphere model (9.0%); dispersion, exaggerated, fringes her edges and the
  # floor she shows (1.0%), and nothing else differs. Identical panels (0%)
  # fail every range.
  "$png_check" --panels-differ "$out/glass.png" 4 3 20 4 0 2 || { echo "FAIL: glass.png, one against two"; exit 1; }
  "$png_check" --panels-differ "$out/glass.png" 4 3 20 4 1 2 || { echo "FAIL: glass.png, sphere against back faces"; exit 1; }
  "$png_check" --panels-differ "$out/glass.png" 4 0.3 3 4 2 3 || { echo "FAIL: glass.png, dispersion"; exit 1; }
  # --glass picks the model: the slab's queen against the default's back faces (the
  # first frame otherwise the same: 0.00% between two runs alike).
  "$chess_room" --size 160x120 --frames 1 --glass slab --dispersion 0 --out "$out/slab" >/dev/null ||
    { echo "FAIL: chess_room --glass slab exited $?"; exit 1; }
  "$png_check" --differ "$out/frame_000.png" "$out/slab/frame_000.png" 0.1 3 ||
    { echo "FAIL: the slab model's frame against the back faces'"; exit 1; }
  # And --glass sphere the sphere model, against the default's back faces.
  "$chess_room" --size 160x120 --frames 1 --glass sphere --out "$out/sphere" >/dev/null ||
    { echo "FAIL: chess_room --glass sphere exited $?"; exit 1; }
  "$png_check" --differ "$out/frame_000.png" "$out/sphere/frame_000.png" 0.2 3 ||
    { echo "FAIL: the sphere model's frame against the back faces'"; exit 1; }
  ;;
help)
  # Every example answers --help with its usage on stdout and exit status 0.
  shift
  for program in "$@"; do
    out=$("$program" --help 2>/dev/null)
    rc=$?
    if ((rc != 0)) || ! grep -q "^usage:" <<<"$out"; then
      echo "FAIL: $program --help exited $rc; stdout: $out"
      exit 1
    fi
    echo "ok: $(basename "$program") --help -> exit 0, $(head -1 <<<"$out")"
  done
  ;;
host)
  # The host example captures its own room, hands the cubemap to the module
  # and draws through the GLSL library (its image tests are host_example_tests).
  host_shader=$2 png_check=$3 out=$4
  rm -rf "$out" && mkdir -p "$out"
  "$host_shader" --size 96 --out "$out/host_shader.png" || { echo "FAIL: host_shader exited $?"; exit 1; }
  check "$out/host_shader.png" 500 96 96
  ;;
misuse)
  # The one parser (examples/common/cli.c) refuses the same mistakes in
  # every program: exit status 2, what was wrong, then the usage.
  shift
  for program in "$@"; do
    for args in "--no-such-option" "--size" "stray-word" "--out"; do
      # shellcheck disable=SC2086 # the words of $args are the arguments
      err=$("$program" $args 2>&1 >/dev/null)
      rc=$?
      if ((rc != 2)) || ! grep -q "^usage:" <<<"$err"; then
        echo "FAIL: $program $args exited $rc; stderr: $err"
        exit 1
      fi
    done
    echo "ok: $(basename "$program") refuses a bad command line with exit 2 and its usage"
  done
  ;;
bad-option)
  chess_room=$2
  for args in "--no-such-option" "--size 12" "--frames zero" "--quality ultra" "--effects sparkles" "--size" \
    "--probe-budget 7" "--glass prism" "--dispersion 11"; do
    # shellcheck disable=SC2086 # the words of $args are the arguments
    err=$("$chess_room" $args 2>&1 >/dev/null)
    rc=$?
    if ((rc == 0)) || ! grep -q "^usage:" <<<"$err"; then
      echo "FAIL: chess_room $args exited $rc; stderr: $err"
      exit 1
    fi
    echo "ok: chess_room $args -> exit $rc, $(head -1 <<<"$err")"
  done
  ;;
viewer)
  viewer=$2 png_check=$3 out=$4
  [[ -n $viewer ]] || skip "chess_viewer not built: SDL2 was not found (Debian: libsdl2-dev)"
  command -v xvfb-run >/dev/null || skip "xvfb-run not found (Debian: xvfb, xauth)"
  rm -rf "$out" && mkdir -p "$out"
  xvfb-run -a -s "-screen 0 800x600x24" "$viewer" --size 320x240 --frames 5 --screenshot "$out/viewer.png" ||
    { echo "FAIL: chess_viewer exited $?"; exit 1; }
  check "$out/viewer.png" 500 320 240
  ;;
*)
  echo "unknown mode $mode" >&2
  exit 2
  ;;
esac
echo "PASS"
