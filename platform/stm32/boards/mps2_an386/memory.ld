/* QEMU -M mps2-an386 (ARM MPS2 FPGA image AN386, Cortex-M4F): the machine the tests run on.
   Code boots from SSRAM1 at 0x0 (4 MiB); data in SSRAM2/3 at 0x20000000 (4 MiB). */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE sections.ld
