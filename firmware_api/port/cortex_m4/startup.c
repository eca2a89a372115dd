/*
 * startup.c: minimal Cortex-M4 start-up for the size image (scripts/firmware-check.sh): the
 * vector table, a reset handler that copies .data, zeroes .bss, enables the FPU and calls
 * main, and a default handler. It is not a board support package; a real board brings its own.
 */
#include <stdint.h>

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
int main(void);

void Reset_Handler(void);
void Default_Handler(void);

void Default_Handler(void) {
  for (;;) {
  }
}

void Reset_Handler(void) {
  const uint32_t *src = &_sidata;
  uint32_t *dst;
  /* CPACR: full access to CP10 and CP11 (the FPU) before any floating-point code runs. */
  *(volatile uint32_t *)0xE000ED88u |= (0xFu << 20);
  __asm volatile("dsb\n isb");
  for (dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (dst = &_sbss; dst < &_ebss;) *dst++ = 0u;
  (void)main();
  for (;;) {
  }
}

typedef void (*vector_t)(void);

/* Initial stack pointer, then the Cortex-M4 system exceptions (NMI .. SysTick). */
__attribute__((section(".isr_vector"), used)) const vector_t auger_vectors[16] = {
    (vector_t)(uintptr_t)&_estack, Reset_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, 0, 0, 0, 0, Default_Handler,
    Default_Handler, 0, Default_Handler, Default_Handler,
};
