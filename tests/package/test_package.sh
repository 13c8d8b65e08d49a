#!/usr/bin/env bash
# The Debian package, as a laboratory receives it: installed into a scratch root with
# `dpkg -x` (nothing of the build or source tree on the way), its control data, file list and
# runtime dependencies checked, its desktop entry, AppStream metadata and manual pages
# validated with Debian's own tools, and the installed programs run: `triaxcal-cli --version`,
# a whole `demo` calibration with its certificates verified, the workbench on an installed
# example, the desktop application's --version (offscreen).
#
# Usage: test_package.sh PACKAGE_DIR VERSION EXPECTED_FILES SOURCE_DIR
#   PACKAGE_DIR     where cpack wrote triaxcal_<version>_<arch>.deb
#   EXPECTED_FILES  the package's file list (tests/package/expected-files.txt), screenshots apart
#   SOURCE_DIR      the project, which the installed command-line programs must not name
set -uo pipefail

package_dir=$1
version=$2
expected_files=$3
source_dir=$4

failures=0
fail() {
    echo "FAIL: $*" >&2
    failures=$((failures + 1))
}
pass() {
    echo "ok: $*"
}

arch=$(dpkg --print-architecture)
deb="$package_dir/triaxcal_${version}_${arch}.deb"
if [ ! -f "$deb" ]; then
    echo "FAIL: no package $deb (cpack -G DEB writes it; the package_deb test makes it)" >&2
    ls -la "$package_dir" >&2 || true
    exit 1
fi

scratch=$(mktemp -d "${TMPDIR:-/tmp}/triaxcal-package.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
root="$scratch/root"
dpkg -x "$deb" "$root" || { echo "FAIL: dpkg -x $deb" >&2; exit 1; }

# --- control data ------------------------------------------------------------------------
field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = triaxcal ] && pass "Package: triaxcal" || fail "Package is '$(field Package)'"
[ "$(field Version)" = "$version" ] && pass "Version: $version" || fail "Version is '$(field Version)', the project's is $version"
[ "$(field Architecture)" = "$arch" ] && pass "Architecture: $arch" || fail "Architecture is '$(field Architecture)'"
[ -n "$(field Maintainer)" ] || fail "no Maintainer"
[ "$(field Section)" = science ] || fail "Section is '$(field Section)'"
depends=$(field Depends)
# Package names of Depends, alternatives included, versions dropped.
depends_names=$(printf '%s\n' "$depends" | tr ',|' '\n\n' | sed -E 's/\(.*\)//; s/:any//; s/^ +//; s/ +$//' | sort -u)
for needed in libqt6sql6-sqlite fonts-dejavu-core libqt6gui6 libqt6widgets6; do
    grep -qx "$needed" <<<"$depends_names" && pass "Depends on $needed" || fail "Depends lacks $needed: $depends"
done
grep -qx qt6-translations-l10n <<<"$(field Recommends | tr ',' '\n' | sed 's/^ *//; s/ .*//')" ||
    fail "Recommends lacks qt6-translations-l10n (Qt's own dialogs in Italian)"

# Every shared library an installed program links comes from a package in Depends.
for binary in "$root"/usr/bin/*; do
    name=$(basename "$binary")
    if readelf -d "$binary" | grep -Eq '\((RPATH|RUNPATH)\)'; then
        fail "$name has an RPATH/RUNPATH: $(readelf -d "$binary" | grep -E 'R(UN)?PATH')"
    fi
    while read -r lib; do
        path=$(ldconfig -p | awk -v l="$lib" '$1 == l && /x86-64|64bit|x86_64/ {print $NF; exit}')
        [ -n "$path" ] || path=$(ldconfig -p | awk -v l="$lib" '$1 == l {print $NF; exit}')
        if [ -z "$path" ]; then
            fail "$name links $lib, which this machine does not have"
            continue
        fi
        owner=$(dpkg -S "$(readlink -f "$path")" 2>/dev/null | head -n1 | cut -d: -f1)
        [ -n "$owner" ] || owner=$(dpkg -S "$path" 2>/dev/null | head -n1 | cut -d: -f1)
        case "$owner" in
            libc6 | libgcc-s1 | libstdc++6) ;; # essential, and shlibdeps names them anyway
        esac
        if [ -z "$owner" ]; then
            fail "$name links $lib ($path), which no Debian package provides"
        elif ! grep -qx "$owner" <<<"$depends_names"; then
            fail "$name links $lib from $owner, which Depends does not name"
        fi
    done < <(readelf -d "$binary" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
done
pass "every linked library's package is in Depends"

# The command-line programs name nothing of the source or build tree (a test-data path, say):
# they run from the installed files alone. (The desktop application names the source tree's
# docs folder as its last place to look for the guides, after the installed one.)
for binary in triaxcal-cli triaxcal-txb-emulator; do
    if strings "$root/usr/bin/$binary" | grep -F -- "$source_dir" > "$scratch/paths.txt"; then
        fail "$binary names the source tree: $(head -n 3 "$scratch/paths.txt")"
    fi
done

# --- file list -----------------------------------------------------------------------------
actual=$(cd "$root" && find . -type f | sed 's|^\./|/|' | grep -v '^/usr/share/triaxcal/docs/screenshots/' | sort)
expected=$(grep -v '^#' "$expected_files" | sed '/^$/d' | sort)
if [ "$actual" = "$expected" ]; then
    pass "file list ($(wc -l <<<"$actual") files besides the screenshots)"
else
    fail "the file list differs from $expected_files (< expected, > installed):"
    diff <(echo "$expected") <(echo "$actual") >&2
fi
# Every image the installed guides show is installed with them.
docs="$root/usr/share/triaxcal/docs"
while IFS= read -r image; do
    [ -f "$docs/$image" ] || fail "the guides show $image, which is not installed"
done < <(grep -ohE '\]\((screenshots/[^) ]+\.png)\)' "$docs"/*.md | sed -E 's/^\]\(//; s/\)$//' | sort -u)
pass "the guides' images are installed"
# Files are root-owned and not writable by others (dpkg-deb -c lists owners).
listing=$(dpkg-deb -c "$deb")
not_root=$(awk '$2 != "root/root"' <<<"$listing")
[ -z "$not_root" ] || fail "files not owned by root/root: $(head -n 3 <<<"$not_root")"
world_writable=$(awk 'substr($1, 9, 1) == "w" && substr($1, 1, 1) != "l"' <<<"$listing")
[ -z "$world_writable" ] || fail "world-writable files in the package: $(head -n 3 <<<"$world_writable")"

# --- desktop entry, AppStream, icon, manual pages --------------------------------------------
desktop="$root/usr/share/applications/org.triaxcal.TriaxCal.desktop"
if desktop-file-validate "$desktop"; then pass "desktop entry validates"; else fail "desktop-file-validate $desktop"; fi
grep -qx 'Exec=triaxcal' "$desktop" || fail "the desktop entry does not start triaxcal"
grep -qx 'Icon=org.triaxcal.TriaxCal' "$desktop" || fail "the desktop entry's icon is not the installed one"
metainfo="$root/usr/share/metainfo/org.triaxcal.TriaxCal.metainfo.xml"
if appstreamcli validate --no-net --pedantic "$metainfo"; then pass "AppStream metainfo validates"; else fail "appstreamcli validate $metainfo"; fi
grep -q "<release version=\"$version\"" "$metainfo" || fail "the metainfo's release is not $version"
icon="$root/usr/share/icons/hicolor/scalable/apps/org.triaxcal.TriaxCal.svg"
xmllint --noout "$icon" && grep -q '<svg' "$icon" && pass "icon is SVG" || fail "the icon is not a well-formed SVG"
for page in triaxcal-cli triaxcal triaxcal-txb-emulator; do
    man="$root/usr/share/man/man1/$page.1.gz"
    if [ ! -f "$man" ]; then
        fail "no manual page $page(1)"
        continue
    fi
    warnings=$(zcat "$man" | groff -man -Tutf8 -ww -z 2>&1)
    [ -z "$warnings" ] && pass "$page(1) formats without warnings" || fail "$page(1): $warnings"
    grep -q "TriaxCal $version" <<<"$(zcat "$man")" || fail "$page(1) is not of version $version"
done

# --- the installed programs -------------------------------------------------------------------
export HOME="$scratch/home" XDG_DATA_HOME="$scratch/home/.local/share"
export XDG_CONFIG_HOME="$scratch/home/.config" XDG_RUNTIME_DIR="$scratch/runtime"
mkdir -p "$HOME" "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
cli="$root/usr/bin/triaxcal-cli"
cd "$scratch" || exit 1

out=$("$cli" --version 2>&1)
[ "$out" = "triaxcal-cli $version" ] && pass "triaxcal-cli --version: $out" || fail "triaxcal-cli --version printed '$out'"
out=$(QT_QPA_PLATFORM=offscreen "$root/usr/bin/triaxcal" --version 2>&1)
grep -q "$version" <<<"$out" && pass "triaxcal --version" || fail "triaxcal --version printed '$out'"
out=$("$root/usr/bin/triaxcal-txb-emulator" --help 2>&1)
grep -q -- '--port' <<<"$out" || fail "triaxcal-txb-emulator --help printed '$out'"

# The manual page documents every command and every option the program's help lists, and
# the help is readable (no UTF-8 read as Latin-1).
man_text=$(zcat "$root/usr/share/man/man1/triaxcal-cli.1.gz" | groff -man -Tascii 2>/dev/null | col -b)
commands=$("$cli" --help | awk '/^Commands:/ {on = 1; next} on && /^  [a-z]/ {print $1} /^$/ && on > 0 && seen {on = 0} on {seen = 1}')
[ -n "$commands" ] || fail "triaxcal-cli --help lists no commands"
for command in $commands; do
    grep -Eq "^ {2,}$command( |$)" <<<"$man_text" || fail "triaxcal-cli(1) has no section for '$command'"
    help=$("$cli" "$command" --help 2>&1)
    if grep -q $'\xc3\xa2\xc2\x80\|\xc3\xa2\xc2\xa6\|â€\|â¦' <<<"$help"; then
        fail "'triaxcal-cli $command --help' shows UTF-8 read as Latin-1: $(grep -m1 'â' <<<"$help")"
    fi
    for option in $(grep -oE -- '--[a-z][a-z0-9-]+' <<<"$help" | sort -u); do
        [ "$option" = --help ] && continue
        grep -q -- "$option" <<<"$man_text" || fail "triaxcal-cli(1) does not document '$command $option'"
    done
done
pass "triaxcal-cli(1) documents the commands: $(echo $commands)"

# A whole calibration from the installed files alone.
db="$scratch/lab.sqlite"
if "$cli" --db "$db" demo --fast --out "$scratch/demo" > "$scratch/demo.log" 2>&1; then
    pass "triaxcal-cli demo --fast"
else
    fail "triaxcal-cli demo --fast failed:"
    tail -n 20 "$scratch/demo.log" >&2
fi
for file in result.json certificate.pdf certificate.xml; do
    [ -s "$scratch/demo/$file" ] || fail "demo wrote no $file"
done
grep -q '"format": *"triaxcal-result/1"' "$scratch/demo/result.json" 2>/dev/null ||
    fail "demo/result.json is not a triaxcal-result/1 file"
for file in certificate.pdf certificate.xml; do
    if "$cli" --db "$db" verify "$scratch/demo/$file" > "$scratch/verify.log" 2>&1; then
        pass "verify $file"
    else
        fail "verify demo/$file: $(cat "$scratch/verify.log")"
    fi
done
# The DCC against the installed official schemas, offline, with the stock xmllint.
schemas="$root/usr/share/triaxcal/schemas"
if XML_CATALOG_FILES="$schemas/catalog.xml" xmllint --nonet --noout \
    --schema "$schemas/triaxcal_certificate_v1.xsd" "$scratch/demo/certificate.xml" > "$scratch/xmllint.log" 2>&1; then
    pass "certificate.xml validates against the installed DCC 3.1.2 schemas"
else
    fail "certificate.xml against the installed schemas: $(tail -n 5 "$scratch/xmllint.log")"
fi
if "$cli" --db "$db" db check --json > "$scratch/check.json" 2>&1; then pass "db check"; else fail "db check: $(cat "$scratch/check.json")"; fi
# The workbench on an installed example: GUM H.2's R, X, Z.
if "$cli" uncertainty "$root/usr/share/triaxcal/examples/gum_h2_impedance.model.json" --trials 20000 > "$scratch/h2.json" 2>&1 &&
    grep -q '"R"' "$scratch/h2.json" && grep -q '"Z"' "$scratch/h2.json"; then
    pass "uncertainty on the installed GUM H.2 example"
else
    fail "uncertainty on the installed example: $(head -c 400 "$scratch/h2.json")"
fi

# apt resolves the package's dependencies from the Debian archive (simulated: nothing is
# installed). Only where apt has package lists (test.sh runs apt-get update when it installs).
if command -v apt-get > /dev/null && [ -n "$(ls /var/lib/apt/lists/ 2>/dev/null | grep -v -e lock -e partial -e auxfiles)" ]; then
    if apt-get install --simulate --no-install-recommends "$deb" > "$scratch/apt.log" 2>&1 &&
        grep -Eq '^(Inst|Conf) triaxcal ' "$scratch/apt.log"; then
        pass "apt-get install --simulate $deb"
    else
        fail "apt-get install --simulate cannot install the package:"
        tail -n 15 "$scratch/apt.log" >&2
    fi
else
    echo "note: apt has no package lists here; the simulated apt install is not tried"
fi

if [ "$failures" -ne 0 ]; then
    echo "$failures check(s) of the package failed" >&2
    exit 1
fi
echo "the package is complete"
