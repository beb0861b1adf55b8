# elf_stack.awk: conservative stack depth of library functions (newlib's
# libm, libgcc) that have no -fstack-usage data, from the disassembly of the
# linked ELF (arm-none-eabi-objdump -d).  A function's frame is the sum of
# every push/vpush/stmdb sp!/sub sp it contains (an over-estimate when they
# sit on different paths); bl/b.w to another function is an edge.  Usage:
#   objdump -d fw.elf | awk -v roots='sin cos atan2' -f elf_stack.awk
# Prints "LIBSTACK <root> <bytes> <chain>" and "LIBSTACK_MAX <bytes>".
function regs(list,    n, a, i, r, lo, hi, cnt) {
    gsub(/[{}]/, "", list)
    n = split(list, a, ",")
    cnt = 0
    for (i = 1; i <= n; i++) {
        r = a[i]
        gsub(/ /, "", r)
        if (index(r, "-")) {
            split(r, b, "-")
            lo = substr(b[1], 2) + 0
            hi = substr(b[2], 2) + 0
            cnt += hi - lo + 1
        } else if (r != "") {
            cnt++
        }
    }
    return cnt
}
/^[0-9a-f]+ <[^>]+>:$/ {
    f = $2
    gsub(/[<>:]/, "", f)
    frame[f] = 0
    next
}
f != "" && /\t(push|stmdb)(\.w)?\t/ {
    if ($0 ~ /stmdb/ && $0 !~ /sp!/)
        next
    s = $0
    sub(/.*\{/, "{", s)
    sub(/\}.*/, "}", s)
    frame[f] += 4 * regs(s)
    next
}
f != "" && /\tvpush(\.64|\.32)?\t/ {
    s = $0
    sub(/.*\{/, "{", s)
    sub(/\}.*/, "}", s)
    frame[f] += (s ~ /d[0-9]/ ? 8 : 4) * regs(s)
    next
}
f != "" && /\tsub(\.w|w)?\tsp, / {
    s = $0
    sub(/.*#/, "", s)
    sub(/[^0-9].*/, "", s)
    frame[f] += s + 0
    next
}
f != "" && /\t(bl|b\.w|b)\t[0-9a-f]+ <[^>+]+>/ {
    t = $0
    sub(/.*</, "", t)
    sub(/>.*/, "", t)
    if (t != f && !((f, t) in seen)) {
        seen[f, t] = 1
        nedge[f]++
        edge[f, nedge[f]] = t
    }
}
function worst(g,    i, t, w, best, bt) {
    if (g in memo)
        return memo[g]
    if (g in onstack)
        return 0    # a tail-call loop inside one routine; frames counted once
    onstack[g] = 1
    best = 0
    bt = ""
    for (i = 1; i <= nedge[g]; i++) {
        t = edge[g, i]
        w = worst(t)
        if (w > best) { best = w; bt = t }
    }
    delete onstack[g]
    memo[g] = frame[g] + best
    next_[g] = bt
    return memo[g]
}
END {
    n = split(roots, r, " ")
    mx = 0
    for (k = 1; k <= n; k++) {
        if (!(r[k] in frame))
            continue
        tot = worst(r[k])
        chain = r[k] "(" frame[r[k]] ")"
        for (g = next_[r[k]]; g != ""; g = next_[g])
            chain = chain " > " g "(" frame[g] ")"
        printf "LIBSTACK %s %d %s\n", r[k], tot, chain
        if (tot > mx)
            mx = tot
    }
    printf "LIBSTACK_MAX %d\n", mx
}
