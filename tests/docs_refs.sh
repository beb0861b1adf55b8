#!/usr/bin/env bash
# ctest docs_refs: every cross-reference into the documentation resolves.
# In every tracked file (sources, scripts, docs; not this one, which
# names the patterns):
#   - a path docs/NAME.md names a file that exists;
#   - docs/NAME.md, "TEXT" (on one line) names a heading of NAME.md that
#     starts with TEXT;
# in every Markdown file:
#   - section "TEXT" names a heading of the same file that starts with TEXT;
#   - a relative link [..](PATH) or [..](PATH#ANCHOR) or [..](#ANCHOR) names
#     a file that exists and, with an anchor, a heading whose GitHub anchor
#     it is.
# Usage: docs_refs.sh SOURCE_DIR
set -uo pipefail
src=${1:?usage: $0 SOURCE_DIR}
cd "$src" || exit 2
nfail=0
nref=0
fail() { echo "FAIL: $*"; nfail=$((nfail + 1)); }

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    mapfile -t files < <(git ls-files | grep -v -e '^fuzz/corpus/' -e '^fuzz/regressions/' \
        -e '^tests/docs_refs.sh$')
else
    mapfile -t files < <(find . -type f -not -path './build*' -not -path './.git/*' \
        -not -path './fuzz/corpus/*' -not -path './fuzz/regressions/*' \
        -not -path ./tests/docs_refs.sh | sed 's|^\./||')
fi

# The headings of a Markdown file, without their #s (fenced code skipped).
headings() {
    awk '/^```/ { code = !code; next } !code && /^#+ / { sub(/^#+ +/, ""); print }' "$1"
}
# GitHub's anchor of a heading: lower case, ASCII punctuation other than
# - and _ dropped, spaces to hyphens.
anchor() {
    printf '%s' "$1" | tr '[:upper:]' '[:lower:]' |
        sed -e 's/[][!"#$%&'\''()*+,./:;<=>?@\\^`{|}~]//g' -e 's/ /-/g'
}
# 0 when a heading of file $1 starts with $2.
has_heading() {
    local h
    while IFS= read -r h; do
        [ "${h#"$2"}" != "$h" ] && return 0
    done < <(headings "$1")
    return 1
}
has_anchor() {
    local h
    while IFS= read -r h; do
        [ "$(anchor "$h")" = "$2" ] && return 0
    done < <(headings "$1")
    return 1
}

for f in "${files[@]}"; do
    [ -f "$f" ] || continue
    grep -Iq . "$f" 2>/dev/null || continue
    # docs/NAME.md paths, and docs/NAME.md, "TEXT" on one line
    while IFS= read -r hit; do
        line=${hit%%:*}
        ref=${hit#*:}
        doc=$(printf '%s' "$ref" | grep -oE '^docs/[A-Za-z0-9_-]+\.md')
        nref=$((nref + 1))
        if [ ! -f "$doc" ]; then
            fail "$f:$line: $doc does not exist"
            continue
        fi
        text=$(printf '%s' "$ref" | sed -n 's/^docs\/[A-Za-z0-9_-]*\.md,\{0,1\} \\\{0,1\}"\([^"\\]*\)\\\{0,1\}"$/\1/p')
        if [ -n "$text" ] && ! has_heading "$doc" "$text"; then
            fail "$f:$line: $doc has no heading \"$text\""
        fi
    done < <(grep -noE 'docs/[A-Za-z0-9_-]+\.md(,? \\?"[^"\\]+\\?")?' "$f" | sed 's/^\([0-9]*\):/\1:/')

    case $f in *.md) ;; *) continue ;; esac
    dir=$(dirname "$f")
    while IFS= read -r hit; do
        line=${hit%%:*}
        text=${hit#*:section \"}
        text=${text%\"}
        nref=$((nref + 1))
        has_heading "$f" "$text" || fail "$f:$line: no heading \"$text\" for section \"$text\""
    done < <(grep -noE '(^|[^.a-z])section "[^"]+"' "$f" | sed 's/:[^s]*section/:section/')
    while IFS= read -r hit; do
        line=${hit%%:*}
        target=${hit#*:](}
        target=${target%)}
        case $target in http://* | https://* | mailto:*) continue ;; esac
        nref=$((nref + 1))
        path=${target%%#*}
        frag=
        [ "$path" != "$target" ] && frag=${target#*#}
        if [ -z "$path" ]; then
            tfile=$f
        else
            tfile=$dir/$path
            if [ ! -e "$tfile" ]; then
                fail "$f:$line: link to $path: no such file"
                continue
            fi
        fi
        if [ -n "$frag" ] && ! has_anchor "$tfile" "$frag"; then
            fail "$f:$line: link to $target: no heading with anchor #$frag"
        fi
    done < <(grep -noE '\]\([^) ]+\)' "$f")
done

[ "$nref" -gt 50 ] || fail "only $nref references found: is the scan broken?"
[ "$nfail" -eq 0 ] || { echo "$nfail broken references"; exit 1; }
echo "ok: $nref references into the documentation resolve"
