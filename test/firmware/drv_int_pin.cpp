// The INT wire on Arduino pin 3 (Mpu6050Config::intPin = 3). This firmware
// defines the pin-3 handler only (MPU6050_DATA_READY_ISR_PIN3), so:
//  " pin4=STATUS"      begin() with intPin 4 (BadArgument)
//  " pin2=STATUS"      begin() with intPin 2, then enableDataReadyInterrupt():
//                      no handler for INT0 (NoHandler)
//  " pin0=STATUS pin0_drdy=N"  begin() with intPin 0 (INT not wired) and
//                      AutoRead enabled: Ok without any handler, and 50 ms
//                      later no pulse counted (none armed; an armed INT0
//                      without a handler would reset the board)
//  " pin3=STATUS"      begin() with intPin 3 and AutoRead enabled (Ok)
//  "case=pin3 drdy= completed= got="  200 ms of AutoRead at 1 kHz (Timer1)
//  "done=1"
#include <avr/interrupt.h>

#include "drv_check.h"
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;
MPU6050_DATA_READY_ISR_PIN3(imu)

int main()
{
    drv_start();

    Mpu6050Config c = drv_config_1khz();
    c.intPin = 4;
    drv_kv("pin4", imu.begin(c));
    c.intPin = 2;
    drv_ok(imu.begin(c), "begin2");
    drv_kv("pin2", imu.enableDataReadyInterrupt(MpuIntMode::AutoRead));
    c.intPin = 0;
    drv_ok(imu.begin(c), "begin0");
    drv_kv("pin0", imu.enableDataReadyInterrupt(MpuIntMode::AutoRead));
    TCNT1 = 0;
    while (TCNT1 < 3125) {}   // 50 ms
    fw_kv("pin0_drdy", imu.dataReadyCount());
    c.intPin = 3;
    drv_ok(imu.begin(c), "begin3");
    drv_kv("pin3", imu.enableDataReadyInterrupt(MpuIntMode::AutoRead));
    fw_newline();

    drv_autoread_200ms(imu, "pin3");
    fw_puts("done=1");
    fw_newline();
    fw_stop();
}
