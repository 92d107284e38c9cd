// Driver test firmware (test/firmware/drv_*.cpp): stop with a readable
// line when a driver call fails, so the test sees " error=WHAT status=NAME".
#ifndef DRV_CHECK_H
#define DRV_CHECK_H

#include "mpu6050gravity/mpu6050.h"

// Print " error=<what> status=<status name>" and end the run (fw_stop).
void drv_fail(const char *what, MpuStatus st) __attribute__((noreturn));
// drv_fail() unless st is Ok.
void drv_ok(MpuStatus st, const char *what);
// "key=<status name>" and a newline.
void drv_line(const char *key, MpuStatus st);
// " key=<status name>", for several on one line.
void drv_kv(const char *key, MpuStatus st);
// " drdy= completed= overrun= dropped= errors=": the interrupt path's
// counters (MPU6050Device::dataReadyCount() ... errorCount()).
void drv_counters(const MPU6050Device &d);
// The start of a driver test firmware: the UART at 1,000,000 baud,
// interrupts on, Timer1 free-running at 16 us a tick (clk/256: TCNT1 is the
// firmware's clock).
void drv_start();
// Mpu6050Config at 1 kHz: DLPF 1, SMPLRT_DIV 0 (RM 4.2, 4.3).
Mpu6050Config drv_config_1khz();
// 200 ms of AutoRead (Timer1 as drv_start() runs it), then
// "case=<tag> drdy= completed= got=" and a newline: the pulses, the reads
// completed and the samples pollSample() gave.
void drv_autoread_200ms(MPU6050Device &d, const char *tag);

#endif
