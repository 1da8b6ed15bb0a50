#!/usr/bin/env bash
# An install plays the shipped walkthrough on its own: installed into a temporary prefix, copied
# elsewhere and the prefix removed (so only the copy can serve it), run from a third folder.
# Usage: install_test.sh BUILD_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" || { cat "$work/install.log"; exit 1; }
cp -a "$work/prefix" "$work/copy"
rm -rf "$work/prefix"
copy="$work/copy"
compgen -G "$copy/lib/*/sketchstage/libsketchstage_image_codec.so" > /dev/null \
  || compgen -G "$copy/lib/sketchstage/libsketchstage_image_codec.so" > /dev/null \
  || { echo "install_test: the install has no lib/ARCH/sketchstage/libsketchstage_image_codec.so" >&2; exit 1; }
for f in bin/sketchstage share/sketchstage/gestures/presentation.json \
         share/sketchstage/scenes/demo_site.gltf share/sketchstage/scripts/presentation_walkthrough.txt \
         share/sketchstage/tablets/devices.txt lib/udev/rules.d/70-sketchstage-tablets.rules \
         share/applications/sketchstage-draw.desktop share/applications/sketchstage-present.desktop \
         share/man/man1/sketchstage.1.gz; do
  [ -f "$copy/$f" ] || { echo "install_test: the install has no $f" >&2; exit 1; }
done
grep -q 'ATTRS{idVendor}=="256c".*TAG+="uaccess"' "$copy/lib/udev/rules.d/70-sketchstage-tablets.rules"
zcat "$copy/share/man/man1/sketchstage.1.gz" | grep -q '^\.SS "sketchstage verify"'
if command -v desktop-file-validate > /dev/null; then
  desktop-file-validate "$copy"/share/applications/*.desktop
fi
"$copy/bin/sketchstage" --version | grep -Eq '^sketchstage [0-9]+\.[0-9]+\.[0-9]+ \((git [0-9a-f]{12}|not from a git checkout)'

mkdir "$work/elsewhere"
cd "$work/elsewhere"
data="$copy/share/sketchstage"
env -u SKETCHSTAGE_DATA_DIR -u SKETCHSTAGE_IMAGE_CODEC \
  "$copy/bin/sketchstage" present "$data/scenes/demo_site.gltf" --script "$data/scripts/presentation_walkthrough.txt" \
  --headless --frames frames --every 540 --size 160x90 --msaa 1 --record walk.ssrec
[ -f frames/frame_001080.png ] || { echo "install_test: no last frame was written" >&2; ls frames >&2; exit 1; }
env -u SKETCHSTAGE_DATA_DIR "$copy/bin/sketchstage" verify walk.ssrec
echo "install_test: the copied install played and verified the walkthrough"
