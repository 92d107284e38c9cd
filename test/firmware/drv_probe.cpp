// Probe and address test: three begin() calls, each bracketed by markers
// (1 before, 2 after) so the test can bound the time begin() takes.
//   1: begin(0x68), genuine WHO_AM_I only
//   2: begin(0x68) accepting the clone IDs
//   3: begin(0x69), genuine only
// After each: " step=N status=NAME whoami=V pwr=PWR_MGMT_1" (pwr only on Ok).
#include <avr/interrupt.h>

#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;

static void step(uint8_t n, uint8_t address, uint8_t accept)
{
    fw_mark(1);
    const MpuStatus st = imu.begin(address, accept);
    fw_mark(2);
    fw_kv("step", n);
    fw_puts(" status=");
    fw_puts_P(mpuStatusName(st));
    fw_kv("whoami", imu.whoAmI());
    if (st == MpuStatus::Ok) {
        uint8_t pwr = 0xFF;
        const MpuStatus rs = imu.readRegister(MPU6050_REG_PWR_MGMT_1, pwr);
        fw_kv("pwr", rs == MpuStatus::Ok ? pwr : -1);
    }
    fw_kv("bound_us", twiTimeoutBound_us(1));
    fw_newline();
}

int main()
{
    fw_uart_begin(1000000);
    sei();
    step(1, MPU6050_ADDRESS_AD0_LOW, 0);
    step(2, MPU6050_ADDRESS_AD0_LOW, MPU6050_ACCEPT_ANY_CLONE);
    step(3, MPU6050_ADDRESS_AD0_HIGH, 0);
    fw_puts("alive=1");
    fw_newline();
    fw_stop();
}
