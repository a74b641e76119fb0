#!/usr/bin/env bash
# The HTML report in a browser: `rad paper` (one trial per set, stills) and `rad run` (a video)
# write index.html and a page per trial; headless Chromium opens each, and the page's own check
# (the body's data-* attributes) says every image decoded, the video's metadata loaded, the
# tables are there and nothing is wider than the window; no console message is logged; a
# screenshot is taken and is not blank. Every link on every page leads to a file that exists.
# `rad report` rebuilds the same bytes. Skipped (exit 77, reason printed) without Chromium.
# usage: html_report.sh RAD SCRATCH_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
# shellcheck source=cli_lib.sh
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$@"

browser=$(command -v chromium || command -v chromium-browser || true)
[ -n "$browser" ] || { echo "SKIP: no chromium (Debian's chromium package)"; exit 77; }

code=$(exit_code "$rad" paper --max-trials 1 --render stills --jobs 2 --out p)
[ "$code" = 0 ] || [ "$code" = 1 ] || { cat err.txt; fail "rad paper (exit $code)"; }
grep -q "report: p/index.html (4 trial pages" out.txt || fail "rad paper: $(tail -3 out.txt)"
code=$(exit_code "$rad" run "$root/tests/scenarios/runner/data/e2e_pain.yaml" --render video --out v --quiet)
[ "$code" = 0 ] || { cat err.txt; fail "rad run --render video (exit $code)"; }

# open PAGE NAME: the DOM after load (NAME.dom), the console (NAME.log), a screenshot (NAME.png).
open_page() {
  # --no-sandbox: CI runs as root; --disable-dev-shm-usage: containers have a small /dev/shm.
  local flags=(--headless=new --no-sandbox --disable-gpu --disable-dev-shm-usage --hide-scrollbars --mute-audio
    --user-data-dir="$PWD/chrome" --window-size=1280,1600 --virtual-time-budget=10000
    --enable-logging=stderr --v=0)
  timeout 120 "$browser" "${flags[@]}" --dump-dom "file://$PWD/$1" >"$2.dom" 2>"$2.log" ||
    fail "chromium --dump-dom $1: $(tail -3 "$2.log")"
  timeout 120 "$browser" "${flags[@]}" --screenshot="$PWD/$2.png" "file://$PWD/$1" \
    >/dev/null 2>>"$2.log" || fail "chromium --screenshot $1: $(tail -3 "$2.log")"
  if grep -q ":CONSOLE" "$2.log"; then
    fail "$1 logged to the console: $(grep ":CONSOLE" "$2.log" | head -3)"
  fi
}

pages=(p/index.html p/*/*/index.html v/index.html v/*/*/index.html)
i=0
for page in "${pages[@]}"; do
  open_page "$page" "page$i"
  i=$((i + 1))
done

/usr/bin/python3 - "${pages[@]}" <<'PY' || fail "a page did not render as it should"
import html.parser, os, re, sys
import matplotlib.image

class Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.targets = []
    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name in ("href", "src") and value and not value.startswith(("#", "data:")):
                self.targets.append(value)

from urllib.parse import unquote
videos = 0
for i, page in enumerate(sys.argv[1:]):
    dom = open(f"page{i}.dom").read()
    body = re.search(r"<body([^>]*)>", dom)
    assert body, (page, dom[:300])
    attrs = dict(re.findall(r'data-([a-z-]+)="([^"]*)"', body.group(1)))
    assert attrs.get("loaded") == "yes", (page, attrs)
    assert attrs["images"] == attrs["images-ok"], (page, attrs)
    assert attrs["videos"] == attrs["videos-ok"], (page, attrs)
    assert int(attrs["tables"]) >= 1, (page, attrs)
    assert int(attrs["scroll-width"]) <= 1280, (page, attrs)
    videos += int(attrs["videos-ok"])
    if page == "p/index.html":
        assert int(attrs["images"]) >= 4, attrs  # one plot per set
        assert int(attrs["tables"]) >= 7, attrs  # trials per set, comparison, tables, verification
        assert 'class="fail"' in dom and 'class="pass"' in dom, "no coloured comparison"
    if page.count("/") == 3:
        assert "<polyline" in dom, f"{page}: no force plot"
    shot = matplotlib.image.imread(f"page{i}.png")
    assert shot.shape[1] >= 1200 and shot.std() > 0.05, (page, shot.shape, shot.std())
    parser = Links()
    parser.feed(open(page).read())
    base = os.path.dirname(page)
    for target in parser.targets:
        assert "://" not in target, (page, target)
        path = os.path.normpath(os.path.join(base, unquote(target)))
        assert os.path.exists(path), (page, target)
assert videos == 1, videos
print(f"{len(sys.argv) - 1} pages rendered; every link resolves")
PY

cp p/index.html index.before
code=$(exit_code "$rad" report p)
[ "$code" = 0 ] || fail "rad report (exit $code): $(cat err.txt)"
cmp -s index.before p/index.html || fail "rad report wrote other bytes"
code=$(exit_code "$rad" report no_such_folder)
[ "$code" = 2 ] || fail "rad report of a missing folder: exit $code"
echo "html_report: the report renders in Chromium"
