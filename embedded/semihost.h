/*
 * ssi embedded: ARM semihosting (BKPT 0xAB on M-profile) for console output
 * and program exit under QEMU or a debug probe; the firmware's only I/O.
 */
#ifndef SSI_EMB_SEMIHOST_H
#define SSI_EMB_SEMIHOST_H

/* Write a NUL-terminated string to the host console (SYS_WRITE0). */
void ssi_semihost_puts(const char *s);

/* End the program (SYS_EXIT): status 0 reports ApplicationExit, which QEMU
 * turns into exit status 0; any other value reports a run-time error,
 * which QEMU turns into exit status 1. */
void ssi_semihost_exit(int status)
#if defined(__GNUC__)
    __attribute__((noreturn))
#endif
    ;

#endif
