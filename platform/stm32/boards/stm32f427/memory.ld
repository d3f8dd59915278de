/* STM32F427VI (Pixhawk-class flight controller): 2 MiB flash at 0x08000000; 256 KiB RAM in all:
   192 KiB SRAM1+2+3 contiguous at 0x20000000 (DMA-capable: sector buffers live here) and 64 KiB
   core-coupled CCM at 0x10000000 (CPU only; free for the control loop's stack in a later change). */
MEMORY
{
  FLASH  (rx)  : ORIGIN = 0x08000000, LENGTH = 2048K
  RAM    (rwx) : ORIGIN = 0x20000000, LENGTH = 192K
  CCMRAM (rw)  : ORIGIN = 0x10000000, LENGTH = 64K
}
INCLUDE sections.ld
