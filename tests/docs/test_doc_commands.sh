#!/usr/bin/env bash
# Runs the commands of one Markdown document the way its reader would, against an installed
# TriaxCal (the Debian package unpacked into a scratch root). Every command in docs/ is
# exercised here or marked as needing hardware (issue 8):
#
#   * Every fenced code block names its language: ```sh for commands, ```text for what a
#     program prints, ```json / ```xml / … for files. A fence without one is refused, so no
#     command hides in an untyped block.
#   * The ```sh blocks of a document run in document order in one bash (set -euo pipefail),
#     in an empty folder with an empty home, the installed /usr/bin first on PATH; variables
#     set in one block are seen by the next. Paths under /usr/ (say
#     /usr/share/triaxcal/examples/…) are those of the installed root. A block must exit 0;
#     one that shows a failure says so itself (`cmd || echo "exit status $?"`).
#   * A block that cannot run here has a marker on the line just before its fence:
#       <!-- docs-test: hardware -->  needs the bench (a MEMS board, a DAQ, an exciter);
#                                     listed, not run.
#       <!-- docs-test: test.sh -->   a build command of the developers: each line must be
#                                     ./test.sh or ./run.sh (which CI itself runs) or begin a
#                                     line of test.sh or run.sh.
#       <!-- docs-test: install -->   installing the package as root: each line must be an
#                                     apt/dpkg command on ./triaxcal_*.deb; tests/package
#                                     installs it (dpkg -x and apt-get --simulate).
#
# Usage: test_doc_commands.sh ROOT SOURCE_DIR DOC.md
#   ROOT        the unpacked package (holds usr/bin/triaxcal-cli)
#   SOURCE_DIR  the project (for test.sh and run.sh)
set -uo pipefail

root=$(readlink -f "$1")
source_dir=$(readlink -f "$2")
doc=$(readlink -f "$3")
name=${doc#"$source_dir"/}

if [ ! -x "$root/usr/bin/triaxcal-cli" ]; then
    echo "FAIL: no installed triaxcal-cli under $root (the package_unpack test makes it)" >&2
    exit 1
fi

scratch=$(mktemp -d "${TMPDIR:-/tmp}/triaxcal-docs.XXXXXX")
cleanup() {
    # Background programs a document started (an emulator, socat) end with it.
    pkill -P $$ 2>/dev/null || true
    rm -rf "$scratch"
}
trap cleanup EXIT

# Split the document into its fenced blocks: blocks/NNN with a header line
# "<line> <language> <marker>" and then the block's text.
mkdir -p "$scratch/blocks"
if ! awk -v dir="$scratch/blocks" -v doc="$name" '
    function flush() { close(file) }
    /^[ \t]*<!-- *docs-test: *[a-z.]+ *-->[ \t]*$/ && !in_block {
        marker = $0; sub(/^[ \t]*<!-- *docs-test: */, "", marker); sub(/ *-->[ \t]*$/, "", marker)
        marker_line = NR; next
    }
    /^[ \t]*```/ {
        if (!in_block) {
            lang = $0; sub(/^[ \t]*```+/, "", lang); sub(/[ \t].*$/, "", lang)
            if (lang == "") {
                printf "%s:%d: a code block without a language (```sh, ```text, ```json …)\n", doc, NR > "/dev/stderr"
                bad = 1
            }
            n++; file = sprintf("%s/%03d", dir, n)
            m = (marker_line == NR - 1) ? marker : "-"
            print NR, lang, m > file
            in_block = 1; marker = ""; next
        } else { in_block = 0; flush(); next }
    }
    in_block { print > file }
    /^[ \t]*$/ { next }
    { if (marker_line != NR) marker = "" }
    END {
        if (in_block) { printf "%s: a code block is never closed\n", doc > "/dev/stderr"; bad = 1 }
        exit bad
    }' "$doc"; then
    exit 1
fi

failures=0
ran=0
hardware=()
script="$scratch/script.sh"
{
    echo 'set -euo pipefail'
    echo 'trap '"'"'echo "FAIL: $__block: \"$BASH_COMMAND\" exited with status $?" >&2'"'"' ERR'
} > "$script"

command_lines() { # the commands of a block: comments and blank lines dropped, \ joined
    sed -e 's/[[:space:]]#.*$//' -e '/^[[:space:]]*#/d' -e '/^[[:space:]]*$/d' "$1" | sed -e ':a' -e '/\\$/N; s/\\\n//; ta'
}

for block in "$scratch"/blocks/*; do
    [ -e "$block" ] || continue
    read -r line lang marker < "$block"
    body="$scratch/body"
    tail -n +2 "$block" > "$body"
    where="$name:$line"
    case "$lang" in
        sh | bash | shell) ;;
        console)
            echo "FAIL: $where: use \`\`\`sh for commands and \`\`\`text for their output, not console" >&2
            failures=$((failures + 1)); continue ;;
        *) continue ;;
    esac
    case "$marker" in
        -)
            # Paths under /usr/ are the installed root's.
            {
                echo "__block='$where'"
                echo "echo '== $where' >&2"
                sed -E "s#(^|[[:space:]=\"':(])/usr/#\\1$root/usr/#g" "$body"
            } >> "$script"
            ran=$((ran + 1)) ;;
        hardware)
            hardware+=("$where") ;;
        test.sh)
            while IFS= read -r cmd; do
                cmd=$(sed -E 's/^[[:space:]]+//; s/[[:space:]]+$//' <<<"$cmd")
                if [[ "$cmd" =~ ^([A-Z_]+=[^[:space:]]+[[:space:]]+)*(sudo[[:space:]]+)?\./(test|run)\.sh([[:space:]].*)?$ ]]; then
                    continue
                fi
                if ! grep -hE '^[[:space:]]*' "$source_dir/test.sh" "$source_dir/run.sh" |
                    sed -E 's/^[[:space:]]+//; s/^nice -n 19 //' | grep -F -- "$cmd" > /dev/null; then
                    echo "FAIL: $where: '$cmd' is marked docs-test: test.sh but test.sh and run.sh do not run it" >&2
                    failures=$((failures + 1))
                fi
            done < <(command_lines "$body" | tr '&' '\n' | sed -E 's/^[[:space:]]*&?[[:space:]]*//; /^$/d')
            ;;
        install)
            while IFS= read -r cmd; do
                if ! [[ "$cmd" =~ ^(sudo[[:space:]]+)?(apt|apt-get|dpkg)[[:space:]].*\./triaxcal_[^[:space:]]*\.deb ]]; then
                    echo "FAIL: $where: '$cmd' is marked docs-test: install but is not apt/dpkg on ./triaxcal_*.deb" >&2
                    failures=$((failures + 1))
                fi
            done < <(command_lines "$body")
            ;;
        *)
            echo "FAIL: $where: unknown marker docs-test: $marker (hardware, test.sh or install)" >&2
            failures=$((failures + 1)) ;;
    esac
done

if [ "$ran" -gt 0 ]; then
    work="$scratch/work"
    mkdir -p "$work" "$scratch/home" "$scratch/runtime"
    chmod 700 "$scratch/runtime"
    (
        cd "$work" &&
            env HOME="$scratch/home" XDG_DATA_HOME="$scratch/home/.local/share" \
                XDG_CONFIG_HOME="$scratch/home/.config" XDG_RUNTIME_DIR="$scratch/runtime" \
                PATH="$root/usr/bin:$PATH" QT_QPA_PLATFORM=offscreen \
                bash "$script"
    ) || failures=$((failures + 1))
fi

echo "$name: $ran command block(s) run, ${#hardware[@]} marked as needing hardware${hardware[*]:+: ${hardware[*]}}"
if [ "$failures" -ne 0 ]; then
    echo "FAIL: $name: $failures problem(s)" >&2
    exit 1
fi
