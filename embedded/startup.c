/*
 * ssi embedded: reset and fault handling for the Cortex-M4F/M7 MPS2 images:
 * the vector table, FPU enable, .data copy and .bss clear before main(),
 * and a fault handler that reports through semihosting and exits non-zero.
 */
#include <stdint.h>

#include "semihost.h"

int main(void);
void ssi_reset_handler(void);
void ssi_fault_handler(void);

/* Linker-script symbols (mps2.ld). */
extern uint32_t __stack_top[];
extern uint32_t __data_load[], __data_start[], __data_end[];
extern uint32_t __bss_start[], __bss_end[];

#define SCB_CPACR (*(volatile uint32_t *)0xE000ED88u)

/* Not inlined into ssi_reset_handler, so nothing the compiler may place in
 * FP registers runs before the FPU is switched on. */
static void __attribute__((noinline)) crt_init(void)
{
    const uint32_t *src = __data_load;
    uint32_t *dst;

    /* The bounds are distinct linker symbols: compare addresses, not
     * pointers into different objects (undefined in ISO C). */
    for (dst = __data_start; (uintptr_t)dst < (uintptr_t)__data_end;)
        *dst++ = *src++;
    for (dst = __bss_start; (uintptr_t)dst < (uintptr_t)__bss_end;)
        *dst++ = 0u;
}

void ssi_reset_handler(void)
{
    /* CP10 and CP11 full access (the FPU), then make it take effect. */
    SCB_CPACR |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    crt_init();
    ssi_semihost_exit(main());
}

void ssi_fault_handler(void)
{
    ssi_semihost_puts("FAULT: processor exception (HardFault, MemManage, "
                      "BusFault, UsageFault or NMI)\n");
    ssi_semihost_exit(1);
}

typedef void (*ssi_vector)(void);

/* Entries 0-15 of the Cortex-M vector table; no interrupts are used. */
__attribute__((section(".isr_vector"), used))
const ssi_vector ssi_vectors[16] = {
    (ssi_vector)(uintptr_t)__stack_top, /* initial main stack pointer */
    ssi_reset_handler,
    ssi_fault_handler, /* NMI        */
    ssi_fault_handler, /* HardFault  */
    ssi_fault_handler, /* MemManage  */
    ssi_fault_handler, /* BusFault   */
    ssi_fault_handler, /* UsageFault */
    0, 0, 0, 0,
    ssi_fault_handler, /* SVCall     */
    ssi_fault_handler, /* DebugMon   */
    0,
    ssi_fault_handler, /* PendSV     */
    ssi_fault_handler  /* SysTick    */
};
