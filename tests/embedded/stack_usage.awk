# stack_usage.awk: worst-case stack depth from GCC's -fcallgraph-info=su
# files (*.ci): frame(f) + max over callees, indirect calls resolved to
# every function whose name matches -v indirect='regex' (the model
# functions called through ssi_model pointers).  Usage:
#   awk -v roots='ssi_newton_solve ssi_cont_step' -v indirect='...' -f stack_usage.awk *.ci
# With -v lib=FILE (the LIBSTACK lines of elf_stack.awk), calls to library
# functions add their depth at the call site; otherwise they count 0.
# Prints "STACK <root> <bytes> <chain>" per root, "EXTERN <names>" for
# callees outside the analysed files (with their depth when known), and
# "ERROR ..." for recursion or dynamic (VLA/alloca) frames; exits 1 after
# any ERROR.
function field(line, key,    i, rest) {
    i = index(line, key ": \"")
    if (i == 0)
        return ""
    rest = substr(line, i + length(key) + 3)
    return substr(rest, 1, index(rest, "\"") - 1)
}
function short(t,    i) {
    # static functions are titled "file.c:name"
    i = match(t, /:[^:\/]+$/)
    return i ? substr(t, i + 1) : t
}
BEGIN {
    if (lib != "") {
        while ((getline l < lib) > 0) {
            split(l, w, " ")
            if (w[1] == "LIBSTACK")
                libd[w[2]] = w[3] + 0
        }
        close(lib)
    }
}
/^node:/ {
    t = field($0, "title")
    lab = field($0, "label")
    if (match(lab, /[0-9]+ bytes \([a-z,]+\)/)) {
        s = substr(lab, RSTART, RLENGTH)
        split(s, w, " ")
        frame[t] = w[1] + 0
        q = w[3]
        gsub(/[()]/, "", q)
        if (q != "static") {
            printf "ERROR %s has a %s frame\n", short(t), q
            bad = 1
        }
        byname[short(t)] = t
    }
    next
}
/^edge:/ {
    s = field($0, "sourcename")
    t = field($0, "targetname")
    if (!((s, t) in seen)) {
        seen[s, t] = 1
        nedge[s]++
        edge[s, nedge[s]] = t
    }
    next
}
function worst(f,    i, t, w, best, bt, c) {
    if (f in memo)
        return memo[f]
    if (f in onstack) {
        printf "ERROR recursion through %s\n", short(f)
        bad = 1
        return 0
    }
    onstack[f] = 1
    best = 0
    bt = ""
    for (i = 1; i <= nedge[f]; i++) {
        t = edge[f, i]
        if (t == "__indirect_call") {
            for (c in frame)
                if (short(c) ~ indirect) {
                    w = worst(c)
                    if (w > best) { best = w; bt = c }
                }
            continue
        }
        if (!(t in frame)) {
            ext[short(t)] = 1
            w = (short(t) in libd) ? libd[short(t)] : 0
            if (!(short(t) in libd))
                unknown[short(t)] = 1
            if (w > best) { best = w; bt = "" ; lbt = short(t) }
            continue
        }
        w = worst(t)
        if (w > best) { best = w; bt = t }
    }
    delete onstack[f]
    memo[f] = frame[f] + best
    next_[f] = bt
    if (bt == "" && best > 0)
        leaf[f] = lbt
    return memo[f]
}
END {
    n = split(roots, r, " ")
    for (k = 1; k <= n; k++) {
        if (!(r[k] in byname)) {
            printf "ERROR no stack information for %s\n", r[k]
            bad = 1
            continue
        }
        f = byname[r[k]]
        total = worst(f)
        chain = short(f) "(" frame[f] ")"
        for (g = f; next_[g] != ""; g = next_[g])
            chain = chain " > " short(next_[g]) "(" frame[next_[g]] ")"
        if (g in leaf)
            chain = chain " > [lib] " leaf[g] "(" libd[leaf[g]] ")"
        printf "STACK %s %d %s\n", r[k], total, chain
    }
    e = ""
    for (x in ext)
        e = e " " x ((x in libd) ? "=" libd[x] : "=?")
    printf "EXTERN%s\n", e
    exit bad
}
