#!/usr/bin/env bash
# qemu_run.sh MACHINE ELF LOG [HOST_REF RTOL STACK_MAX]: run a semihosting
# firmware on qemu-system-arm (timeout 120 s) and, when HOST_REF is given,
# check its records against the host with `host_ref compare`.  Exit 77
# (ctest SKIP) only when the cross toolchain or QEMU is not installed.
set -uo pipefail
machine=$1
elf=$2
log=$3
for tool in arm-none-eabi-gcc qemu-system-arm; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "SKIP: $tool not found (apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm)"
        exit 77
    fi
done
if [[ ! -f $elf ]]; then
    echo "FAIL: $elf missing although the toolchain is installed (did embedded_cross_build fail?)"
    exit 1
fi
timeout 120 qemu-system-arm -M "$machine" -nographic -monitor none \
    -serial none -semihosting-config enable=on,target=native \
    -kernel "$elf" >"$log" 2>&1
rc=$?
grep -v '^[#P]' "$log" | head -40
if [[ $rc != 0 ]]; then
    echo "FAIL: firmware exited with status $rc under QEMU (124 = timeout); log: $log"
    tail -5 "$log"
    exit 1
fi
if [[ $# -ge 6 ]]; then
    "$4" compare "$log" --rtol "$5" --stack-max "$6"
    exit $?
fi
echo "PASS: firmware ran to completion under QEMU"
