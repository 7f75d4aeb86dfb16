#!/usr/bin/env bash
# Installs the Debian package into a scratch root (dpkg -x, no root rights needed) and runs what it
# installed: magcal --version, magcal wmm, magcal-sim --help, and magcal-workstation under Xvfb
# until its main window is mapped. Also checks the icon, the desktop entry and the man pages.
#   tests/packaging/test_package.sh PACKAGE.deb
#   tests/packaging/test_package.sh --find BUILD_DIR   (ctest: the newest .deb there; 77 = skip)
set -uo pipefail

fail() { echo "FAIL: $*" >&2; exit 1; }
note() { echo "  $*"; }

if [ "${1:-}" = "--find" ]; then
  build=${2:?--find needs the build folder}
  deb=$(ls -t "$build"/magcal-workstation_*.deb 2>/dev/null | head -n 1)
  [ -n "$deb" ] || { echo "no package in $build: run ./magcal.sh package"; exit 77; }
  if [ -e "$build/bin/magcal-workstation" ] && [ "$build/bin/magcal-workstation" -nt "$deb" ]; then
    echo "$deb is older than the build: run ./magcal.sh package"; exit 77
  fi
else
  deb=${1:?usage: test_package.sh PACKAGE.deb | --find BUILD_DIR}
fi
[ -f "$deb" ] || fail "$deb: no such file"

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
root=$scratch/root
echo "package $deb -> $root"
dpkg-deb --info "$deb" >"$scratch/info" || fail "dpkg-deb cannot read $deb"
grep -q '^ Package: magcal-workstation$' "$scratch/info" || fail "control file: wrong package name"
grep -q '^ Depends: .*libqt5widgets5' "$scratch/info" || fail "control file: no Qt dependency (shlibdeps)"
grep -q '^ Depends: .*libqt5svg5' "$scratch/info" || fail "control file: no libqt5svg5 (SVG icons)"
dpkg -x "$deb" "$root" || fail "dpkg -x failed"

for f in usr/bin/magcal usr/bin/magcal-sim usr/bin/magcal-workstation \
  usr/share/magcal/wmm/WMM2025.COF usr/share/applications/magcal-workstation.desktop \
  usr/share/icons/hicolor/scalable/apps/magcal-workstation.svg \
  usr/share/icons/hicolor/48x48/apps/magcal-workstation.png \
  usr/share/icons/hicolor/256x256/apps/magcal-workstation.png \
  usr/share/man/man1/magcal.1.gz usr/share/man/man1/magcal-sim.1.gz \
  usr/share/man/man1/magcal-workstation.1.gz \
  usr/share/magcal-workstation/translations/magcal_zh_CN.qm; do
  [ -s "$root/$f" ] || fail "$f missing or empty"
done
note "files: programs, WMM coefficients, desktop entry, icons, man pages"

# The desktop entry names the installed icon and an installed program.
desktop=$root/usr/share/applications/magcal-workstation.desktop
grep -qx 'Icon=magcal-workstation' "$desktop" || fail "desktop entry: no Icon=magcal-workstation"
grep -qx 'Exec=magcal-workstation' "$desktop" || fail "desktop entry: Exec is not magcal-workstation"
if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate "$desktop" || fail "desktop-file-validate"
fi
png=$root/usr/share/icons/hicolor/48x48/apps/magcal-workstation.png
[ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "48x48 icon is not a PNG"
[ "$(od -An -tu1 -j16 -N8 "$png" | awk '{print ($1*16777216+$2*65536+$3*256+$4) "x" ($5*16777216+$6*65536+$7*256+$8)}')" = 48x48 ] ||
  fail "48x48 icon has another size"
note "desktop entry and icon consistent"

# Man pages: generated from the help text, so every magcal command has its section.
page=$scratch/magcal.1
gzip -dc "$root/usr/share/man/man1/magcal.1.gz" >"$page" || fail "magcal.1.gz is not gzip"
grep -q '^\.TH MAGCAL 1' "$page" || fail "magcal.1 has no .TH header"
export LD_LIBRARY_PATH="$root/usr/lib:$root/usr/lib/x86_64-linux-gnu${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
commands=$("$root/usr/bin/magcal" help | sed -n 's/^  \([a-z][a-z0-9-]*\) .*/\1/p')
[ -n "$commands" ] || fail "magcal help lists no commands"
for c in $commands; do
  grep -q "^\.SS $(printf '%s' "$c" | sed 's/-/\\\\-/g')\$" "$page" || fail "magcal.1 lacks command $c"
done
if command -v groff >/dev/null; then
  groff -man -Tutf8 -ww -z "$page" 2>"$scratch/groff.err" || fail "groff cannot format magcal.1"
  [ ! -s "$scratch/groff.err" ] || fail "groff warnings: $(head -3 "$scratch/groff.err")"
fi
note "man pages: $(echo $commands | wc -w) commands in magcal.1"

# The installed programs.
version=$("$root/usr/bin/magcal" --version) || fail "magcal --version failed"
[[ "$version" =~ ^magcal\ [0-9]+\.[0-9]+\.[0-9]+$ ]] || fail "magcal --version printed '$version'"
note "$version"
wmm=$("$root/usr/bin/magcal" wmm --location 52.52,13.40 --date 2026-12-14) || fail "magcal wmm failed"
# Berlin, WMM2025: total field about 49.9 uT, inclination about 68 deg.
total=$(echo "$wmm" | awk '/total F/ {print $3}')
dip=$(echo "$wmm" | awk '/inclination/ {print $2}')
awk -v f="$total" -v i="$dip" 'BEGIN {exit !(f > 49 && f < 51 && i > 67 && i < 69.5)}' ||
  fail "magcal wmm: F=$total uT, inclination=$dip deg are not Berlin's"
installed=$(MAGCAL_RESOURCES="$root/usr/share/magcal" "$root/usr/bin/magcal" wmm --location 52.52,13.40 --date 2026-12-14) ||
  fail "magcal wmm with the installed coefficient file failed"
[ "$installed" = "$wmm" ] || fail "installed WMM2025.COF gives another field than the built-in one"
note "magcal wmm: F = $total uT, inclination $dip deg (installed coefficients agree)"
"$root/usr/bin/magcal-sim" --help | grep -q '^usage: magcal-sim' || fail "magcal-sim --help"

# The installed programs find the installed translations: a Chinese report from the installed
# magcal (it fails with "no translation" when the .qm is not found) holds Chinese text.
"$root/usr/bin/magcal" simulate --scenario tumble --samples 300 --seed 3 -o "$scratch/sim.csv" \
  --truth "$scratch/truth.json" >/dev/null 2>&1 || fail "installed magcal simulate failed"
"$root/usr/bin/magcal" fit "$scratch/sim.csv" -o "$scratch/cal.json" >/dev/null 2>&1 ||
  fail "installed magcal fit failed"
"$root/usr/bin/magcal" report "$scratch/cal.json" -o "$scratch/report-zh.html" --lang zh_CN ||
  fail "installed magcal report --lang zh_CN did not find the installed translations"
grep -q '磁力计校准证书' "$scratch/report-zh.html" || fail "the installed Chinese report is not Chinese"
note "translations: installed .qm found by the installed magcal (Chinese report)"

# The workstation under a virtual X server: its main window must appear, and it must still be
# running when timeout stops it (exit 124), not have crashed.
command -v xvfb-run >/dev/null || fail "xvfb-run not installed (./magcal.sh setup)"
command -v xwininfo >/dev/null || fail "xwininfo not installed (x11-utils, ./magcal.sh setup)"
export HOME=$scratch/home XDG_CONFIG_HOME=$scratch/home/.config QT_QPA_PLATFORM=xcb
mkdir -p "$XDG_CONFIG_HOME"
cat >"$scratch/gui.sh" <<'GUI'
#!/usr/bin/env bash
timeout 12 "$1" --demo --lang en >"$2/gui.log" 2>&1 &
pid=$!
seen=0
for _ in $(seq 115); do
  if xwininfo -root -tree 2>/dev/null | grep -q '"MagCal Workstation"'; then seen=1; break; fi
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
wait "$pid"
echo "$? $seen" >"$2/gui.result"
GUI
# Several X servers may start at once on a shared machine: begin the free-display search away from
# xvfb-run's default 99, and retry once when the X connection itself failed (not the program).
for attempt in 1 2; do
  rm -f "$scratch/gui.result"
  xvfb-run -a -n $((200 + RANDOM % 500)) -s "-screen 0 1600x1000x24 +extension GLX" \
    bash "$scratch/gui.sh" "$root/usr/bin/magcal-workstation" "$scratch"
  grep -qE 'could not connect to display|Could not load the Qt platform plugin "xcb"' \
    "$scratch/gui.log" 2>/dev/null || break
  note "attempt $attempt: no X connection ($(head -1 "$scratch/gui.log")), retrying"
done
read -r rc seen <"$scratch/gui.result" || fail "the workstation run left no result"
[ "$seen" = 1 ] || fail "no 'MagCal Workstation' window appeared (exit $rc): $(tail -5 "$scratch/gui.log")"
[ "$rc" = 124 ] || fail "the workstation exited with $rc before the timeout: $(tail -5 "$scratch/gui.log")"
note "magcal-workstation --demo: window mapped, still running after 12 s (timeout exit 124)"
echo "PASS"
