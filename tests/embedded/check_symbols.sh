#!/usr/bin/env bash
# check_symbols.sh NM ARCHIVE...: the freestanding core must not reference
# allocation, stdio, process control or other hosted-library symbols.  Every
# symbol an archive uses but does not define must be on the allow-list
# (libm, mem*, the ARM EABI and stack-protector runtime); the deny-list
# gives the message for the classic offenders.  Exit 0 clean, 1 otherwise.
set -euo pipefail
nm_tool=$1
shift
allow='^(sqrtf?|sinf?|cosf?|sincosf?|tanf?|atan2f?|atanf?|fabsf?|hypotf?|expf?|logf?|powf?|floorf?|ceilf?|fmaxf?|fminf?|fmodf?|copysignf?|memcpy|memset|memmove|__aeabi_[a-z0-9]+|__stack_chk_fail|__stack_chk_guard)$'
deny='^(malloc|calloc|realloc|free|aligned_alloc|posix_memalign|_sbrk|sbrk|printf|fprintf|sprintf|snprintf|vprintf|vfprintf|vsnprintf|puts|fputs|putchar|fputc|fwrite|fopen|fclose|exit|_exit|_Exit|abort|atexit|__assert_fail|__assert_func|getenv|system|time|clock|rand|srand|signal|raise|longjmp|setjmp|stdout|stderr|__errno_location|__errno)$'
status=0
for a in "$@"; do
    if [[ ! -f $a ]]; then
        echo "FAIL: $a does not exist"
        status=1
        continue
    fi
    defined=$("$nm_tool" --defined-only "$a" | awk 'NF == 3 { print $3 }' | sort -u)
    used=$("$nm_tool" -u "$a" | awk 'NF >= 1 && $NF !~ /:$/ { print $NF }' | sort -u)
    ext=$(comm -23 <(printf '%s\n' "$used") <(printf '%s\n' "$defined") | sed '/^$/d')
    echo "$a: external references: $(echo $ext)"
    for s in $ext; do
        if [[ $s =~ $deny ]]; then
            echo "FAIL: $a references $s (allocation, stdio or process control)"
            status=1
        elif ! [[ $s =~ $allow ]]; then
            echo "FAIL: $a references $s, which is not on the freestanding allow-list"
            status=1
        fi
    done
done
[[ $status == 0 ]] && echo "PASS: no hosted-library references"
exit $status
