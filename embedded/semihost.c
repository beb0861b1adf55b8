/*
 * ssi embedded: the semihosting calls of semihost.h.  r0 carries the
 * operation and r1 its argument; the debugger (here QEMU with
 * -semihosting-config enable=on) services the BKPT 0xAB trap.
 */
#include "semihost.h"

#define SYS_WRITE0 0x04
#define SYS_EXIT 0x18
#define ADP_STOPPED_APPLICATION_EXIT 0x20026
#define ADP_STOPPED_RUN_TIME_ERROR 0x20023

static int semihost_call(int op, const void *arg)
{
    register int r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;

    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void ssi_semihost_puts(const char *s)
{
    (void)semihost_call(SYS_WRITE0, s);
}

void ssi_semihost_exit(int status)
{
    /* On 32-bit ARM, SYS_EXIT takes the reason code itself in r1. */
    const int reason = status == 0 ? ADP_STOPPED_APPLICATION_EXIT
                                   : ADP_STOPPED_RUN_TIME_ERROR;

    for (;;)
        (void)semihost_call(SYS_EXIT, (const void *)reason);
}
