#!/usr/bin/env bash
# oitbench-view under Xvfb on lavapipe: its screenshot after 30 frames without the panel
# (--no-overlay) matches `oitbench render` of the same view within 1/255, with the panel it
# differs, settings made through the panel's controls (--control) render what `oitbench render`
# does with them, and cycling through every technique with the panel shown and validation on
# ends with no validation message (none at exit: nothing leaked); the shadowing workload shows
# what `oitbench shadow` renders.
# Usage: viewer_test.sh VIEW OITBENCH
set -euo pipefail
view="$1"
oitbench="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
xvfb() { xvfb-run -a -s "-screen 0 1280x1024x24" "$@"; }

xvfb "$view" --scene quads --technique linked-list --width 320 --height 240 --no-overlay \
  --screenshot "$work/v.png" --frames 30 --validate 2>"$work/view.log" ||
  { cat "$work/view.log"; exit 1; }
"$oitbench" render --scene quads --technique linked-list --width 320 --height 240 \
  --out "$work/r.png" >/dev/null
/usr/bin/python3 - "$work/v.png" "$work/r.png" <<'PY'
import sys
import numpy as np
from PIL import Image
v, r = (np.asarray(Image.open(p).convert("RGBA"), dtype=np.int16) for p in sys.argv[1:])
assert v.shape == r.shape, (v.shape, r.shape)
worst = int(np.abs(v - r).max())
print(f"viewer screenshot against render: max difference {worst}/255")
assert worst <= 1, worst
assert (r[..., :3].max() > 0), "blank render"
PY
if grep -q "^validation:" "$work/view.log"; then cat "$work/view.log"; exit 1; fi

# The panel is drawn over the presented image (and so into the screenshot), validation on.
xvfb "$view" --scene quads --technique linked-list --width 320 --height 240 \
  --screenshot "$work/p.png" --frames 3 --validate 2>"$work/panel.log" ||
  { cat "$work/panel.log"; exit 1; }
if grep -q "^validation:" "$work/panel.log"; then cat "$work/panel.log"; exit 1; fi
/usr/bin/python3 - "$work/p.png" "$work/v.png" <<'PY'
import sys
import numpy as np
from PIL import Image
p, v = (np.asarray(Image.open(f).convert("RGBA"), dtype=np.int16) for f in sys.argv[1:])
changed = float((np.abs(p - v).max(axis=2) > 8).mean())
print(f"viewer: the panel covers {100 * changed:.1f}% of the window")
assert 0.02 < changed < 0.95, changed
PY

# Settings made through the panel's controls: the image is what render makes of them.
xvfb "$view" --scene quads --technique linked-list --width 320 --height 240 --no-overlay \
  --control technique=freepipe --control knob:k=2 --control scene=layers:n=8 \
  --screenshot "$work/c.png" --frames 3 --validate 2>"$work/control.log" ||
  { cat "$work/control.log"; exit 1; }
if grep -q "^validation:" "$work/control.log"; then cat "$work/control.log"; exit 1; fi
"$oitbench" render --scene layers:n=8 --technique freepipe --knob k=2 --width 320 --height 240 \
  --out "$work/rc.png" >/dev/null
"$oitbench" render --scene layers:n=8 --technique freepipe --width 320 --height 240 \
  --out "$work/rd.png" >/dev/null
/usr/bin/python3 - "$work/c.png" "$work/rc.png" "$work/rd.png" <<'PY'
import sys
import numpy as np
from PIL import Image
c, r, d = (np.asarray(Image.open(f).convert("RGBA"), dtype=np.int16) for f in sys.argv[1:])
assert int(np.abs(c - r).max()) <= 1, int(np.abs(c - r).max())
assert int(np.abs(c - d).max()) > 8, "k=2 must differ from the default k on 8 layers"
print("viewer: --control technique, knob and scene render what render renders")
PY
if "$view" --control knob:nope=1 --frames 1 2>"$work/badcontrol.log"; then
  echo "FAIL: an unknown knob was accepted"; exit 1
fi
grep -q "nope" "$work/badcontrol.log" || { echo "FAIL: no clear error"; cat "$work/badcontrol.log"; exit 1; }

# Multisampled: the resolved image, as render writes it.
xvfb "$view" --scene teapot --technique linked-list --samples 4 --width 160 --height 120 --no-overlay \
  --screenshot "$work/v4.png" --frames 3 --validate 2>"$work/view4.log" ||
  { cat "$work/view4.log"; exit 1; }
"$oitbench" render --scene teapot --technique linked-list --samples 4 --width 160 --height 120 \
  --out "$work/r4.png" >/dev/null
/usr/bin/python3 - "$work/v4.png" "$work/r4.png" <<'PY'
import sys
import numpy as np
from PIL import Image
v, r = (np.asarray(Image.open(p).convert("RGBA"), dtype=np.int16) for p in sys.argv[1:])
assert v.shape == r.shape and int(np.abs(v - r).max()) <= 1, int(np.abs(v - r).max())
PY
if grep -q "^validation:" "$work/view4.log"; then cat "$work/view4.log"; exit 1; fi

# The shadowing workload (W, or --control workload=shadow): what `oitbench shadow` renders.
xvfb "$view" --scene dragon:res=4 --control workload=shadow --width 160 --height 120 --no-overlay \
  --screenshot "$work/s.png" --frames 2 --validate 2>"$work/shadow.log" ||
  { cat "$work/shadow.log"; exit 1; }
if grep -q "^validation:" "$work/shadow.log"; then cat "$work/shadow.log"; exit 1; fi
grep -q "^oitbench-view: dragon:res=4 / shadow | .* rays/s" "$work/shadow.log" ||
  { echo "FAIL: no shadowing title"; cat "$work/shadow.log"; exit 1; }
"$oitbench" shadow --scene dragon:res=4 --width 160 --height 120 --frames 1 --warmup 0 \
  --out "$work/rs.png" >/dev/null
/usr/bin/python3 - "$work/s.png" "$work/rs.png" <<'PY'
import sys
import numpy as np
from PIL import Image
v, r = (np.asarray(Image.open(p).convert("RGBA"), dtype=np.int16) for p in sys.argv[1:])
assert v.shape == r.shape and int(np.abs(v - r).max()) <= 1, int(np.abs(v - r).max())
print("viewer: the shadowing workload shows what oitbench shadow renders")
PY

xvfb "$view" --scene quads --cycle --frames 2 --width 160 --height 120 --validate \
  2>"$work/cycle.log" || { cat "$work/cycle.log"; exit 1; }
if grep -q "^validation:" "$work/cycle.log"; then
  echo "FAIL: validation messages while cycling"; cat "$work/cycle.log"; exit 1
fi
techniques=$("$oitbench" list --json | /usr/bin/python3 -c "import json,sys; print(len(json.load(sys.stdin)['techniques']))")
seen=$(grep -c "^oitbench-view: quads / " "$work/cycle.log" | tr -d ' ')
shown=$(grep "^oitbench-view: quads / " "$work/cycle.log" | sed 's|^oitbench-view: quads / \([a-z-]*\).*|\1|' | sort -u | wc -l)
[ "$shown" -eq "$techniques" ] || { echo "FAIL: cycled $shown of $techniques techniques"; cat "$work/cycle.log"; exit 1; }
echo "viewer: screenshot matches render; cycled $shown techniques ($seen title updates), no validation message"

# No display: a clear error, not a crash.
if DISPLAY= WAYLAND_DISPLAY= "$view" --frames 1 2>"$work/nodisplay.log"; then
  echo "FAIL: viewer ran without a display"; exit 1
fi
grep -q "oitbench-view: error: cannot open a window" "$work/nodisplay.log" ||
  { cat "$work/nodisplay.log"; exit 1; }
