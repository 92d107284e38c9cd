// The INT pins of the board the firmware is built for, through the driver's
// own constants (MPU6050_INT_PIN, MPU6050_DATA_READY_ISR): built for the
// ATmega328P (build/firmware/) and for the ATmega32U4 (build/firmware-32u4/,
// run with mpusim --mcu atmega32u4), one source for both.
//  "pins=P,P,... default=N macro=N"  the intPin values 0..9 begin()
//                      accepts, Mpu6050Config's default and MPU6050_INT_PIN
//  " p0=STATUS ... p9=STATUS"  begin()'s result for each intPin 0..9
//  "case=default drdy= completed= got="  begin() with the default
//                      configuration, AutoRead on MPU6050_DATA_READY_ISR's
//                      vector, 200 ms at 1 kHz (Timer1)
//  "done=1"
#include <avr/interrupt.h>

#include "drv_check.h"
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;
MPU6050_DATA_READY_ISR(imu)

int main()
{
    drv_start();

    Mpu6050Config c = drv_config_1khz();
    MpuStatus st[10];
    fw_puts("pins=");
    bool first = true;
    for (uint8_t p = 0; p <= 9; ++p) {
        c.intPin = p;
        st[p] = imu.begin(c);
        if (st[p] != MpuStatus::Ok) continue;
        if (!first) fw_putc(',');
        fw_put_u32(p);
        first = false;
    }
    fw_kv("default", Mpu6050Config().intPin);
    fw_kv("macro", MPU6050_INT_PIN);
    fw_newline();
    char key[3] = {'p', '0', 0};
    for (uint8_t p = 0; p <= 9; ++p) {
        key[1] = static_cast<char>('0' + p);
        drv_kv(key, st[p]);
    }
    fw_newline();

    drv_ok(imu.begin(Mpu6050Config()), "begin_default");
    Mpu6050Config d = drv_config_1khz();
    drv_ok(imu.begin(d), "begin");
    drv_ok(imu.enableDataReadyInterrupt(MpuIntMode::AutoRead), "autoread");
    drv_autoread_200ms(imu, "default");
    fw_puts("done=1");
    fw_newline();
    fw_stop();
}
