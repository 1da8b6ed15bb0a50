#!/usr/bin/env bash
# The Debian package: built by CPack from this build, its files and dependencies checked, installed
# by dpkg into a throwaway root, and the walkthrough played from there.
# Usage: deb_package_test.sh BUILD_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cpack --config "$build/CPackConfig.cmake" -B "$work/pkg" > "$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; exit 1; }
deb="$(ls "$work"/pkg/sketchstage_*_amd64.deb)"
echo "deb_package_test: built $(basename "$deb")"
contents="$(dpkg-deb -c "$deb")"
for f in usr/bin/sketchstage usr/lib/x86_64-linux-gnu/sketchstage/libsketchstage_image_codec.so usr/share/sketchstage/gestures/presentation.json \
         usr/share/sketchstage/scenes/demo_site.gltf usr/lib/udev/rules.d/70-sketchstage-tablets.rules \
         usr/share/applications/sketchstage-present.desktop usr/share/man/man1/sketchstage.1.gz; do
  grep -q " \./$f\$" <<< "$contents" || { echo "deb_package_test: the package has no /$f" >&2; exit 1; }
done

# Every dependency is a Debian 12 package, and this machine (Debian 12) has each one.
depends="$(dpkg-deb -f "$deb" Depends)"
echo "deb_package_test: Depends: $depends"
for name in libglfw3 libopenimageio2.4 libhidapi-hidraw0 libosmesa6 libgl1-mesa-dri; do
  grep -q "\b$name\b" <<< "$depends" || { echo "deb_package_test: Depends names no $name" >&2; exit 1; }
done
for dep in $(tr ',' '\n' <<< "$depends" | sed 's/(.*)//; s/|.*//; s/ //g'); do
  dpkg-query -W -f='${Status}' "$dep" 2> /dev/null | grep -q 'install ok installed' \
    || { echo "deb_package_test: $dep (a dependency) is not installed here" >&2; exit 1; }
done
# What `apt-get install ./PACKAGE.deb` would do, without doing it: all dependencies met.
if command -v apt-get > /dev/null; then
  apt-get install --simulate --no-download "$deb" > "$work/apt.log" 2>&1 || { cat "$work/apt.log"; exit 1; }
  grep -q '^Inst sketchstage' "$work/apt.log" || { cat "$work/apt.log"; exit 1; }
fi

# A module, not a library: no ldconfig call, so no maintainer script to run in a root.
if dpkg-deb -I "$deb" | grep -Eq '^ +[0-9]+ bytes, +[0-9]+ lines +\* *(postinst|preinst|prerm|postrm)'; then
  echo "deb_package_test: the package has maintainer scripts" >&2; dpkg-deb -I "$deb" >&2; exit 1
fi
# Installed by dpkg into a throwaway root (its own empty package database), then played.
root="$work/root"
mkdir -p "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/updates"
touch "$root/var/lib/dpkg/status"
dpkg --root="$root" --force-depends --force-not-root --log=/dev/null -i "$deb" > "$work/dpkg.log" 2>&1 \
  || { cat "$work/dpkg.log"; exit 1; }
mkdir "$work/elsewhere"
cd "$work/elsewhere"
data="$root/usr/share/sketchstage"
env -u SKETCHSTAGE_DATA_DIR -u SKETCHSTAGE_IMAGE_CODEC \
  "$root/usr/bin/sketchstage" present "$data/scenes/demo_site.gltf" --script "$data/scripts/presentation_walkthrough.txt" \
  --headless --frames frames --every 1080 --size 160x90 --msaa 1
[ -f frames/frame_001080.png ] || { echo "deb_package_test: no last frame was written" >&2; exit 1; }
echo "deb_package_test: the package installed into a throwaway root and played the walkthrough"
