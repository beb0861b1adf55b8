# map_sizes.awk: bytes that objects of one archive contribute to a linked
# image, from a GNU ld map file (-Wl,-Map).  Usage:
#   awk -v archive=libssi_core_m4f.a -f map_sizes.awk fw.map
# Prints "text <n> data <n> bss <n>": text = .text + .rodata (flash),
# data = .data (flash and RAM), bss = .bss (RAM); .ARM.exidx counts as text.
/^Linker script and memory map/ { inmap = 1; next }
!inmap { next }
/^\.[A-Za-z_.]+/ { out = $1 }          # an output section starts
/^ \.[^ ]+$/ { pending = 1; next }    # input section name alone on a line
{
    size = ""; file = ""
    if (pending && $1 ~ /^0x/ && $2 ~ /^0x/) {
        size = $2; file = $3
    } else if ($1 ~ /^\./ && $2 ~ /^0x/ && $3 ~ /^0x/) {
        size = $3; file = $4
    }
    pending = 0
    if (size == "" || index(file, archive "(") == 0)
        next
    n = strtonum_(size)
    if (out == ".data")
        data += n
    else if (out == ".bss")
        bss += n
    else if (out == ".text" || out == ".ARM.exidx")
        text += n
}
function strtonum_(h,    i, c, v) {
    v = 0
    h = tolower(substr(h, 3))
    for (i = 1; i <= length(h); i++) {
        c = index("0123456789abcdef", substr(h, i, 1)) - 1
        v = v * 16 + c
    }
    return v
}
END { printf "text %d data %d bss %d\n", text, data, bss }
