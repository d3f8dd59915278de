# platform/stm32: Cortex-M4F bare-metal start-up, linker scripts, semihosting, firmware images.
