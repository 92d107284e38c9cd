// restore(wasAsleep): the part re-initialised with the settings the driver
// last wrote, without the caller keeping its configuration. The scenario
// resets the part at 0.5 s (every register at its default, asleep) and
// takes it off the bus from 1.0 s to 1.2 s. One " name=VALUE" line per
// check; statuses by name.
#include <util/delay.h>
#include <avr/interrupt.h>

#include "drv_check.h"
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;

// The registers restore() writes, read back (-1 when the read fails).
static void regs(const char *tag)
{
    static const uint8_t r[] = {MPU6050_REG_PWR_MGMT_1, MPU6050_REG_CONFIG, MPU6050_REG_SMPLRT_DIV,
                                MPU6050_REG_GYRO_CONFIG, MPU6050_REG_ACCEL_CONFIG};
    static const char *const name[] = {"pwr", "config", "div", "gyro", "accel"};
    for (uint8_t i = 0; i < sizeof r; ++i) {
        uint8_t v = 0;
        const int32_t got = imu.readRegister(r[i], v) == MpuStatus::Ok ? (int32_t)v : -1;
        fw_puts(tag);
        fw_putc('_');
        fw_line(name[i], got);
    }
}

int main()
{
    fw_uart_begin(1000000);
    sei();
    bool asleep = true;

    // Never begun: nothing to restore; the poll time-out has its default.
    MPU6050Device fresh;
    drv_line("fresh_restore", fresh.restore(asleep));
    fw_line("fresh_asleep", asleep);
    fw_line("fresh_poll_timeout", fresh.pollTimeout());
    fresh.setPollTimeout(7);
    fw_line("set_poll_timeout", fresh.pollTimeout());

    Mpu6050Config c;
    c.dlpf = 2;
    c.sampleRateDivider = 4;
    c.gyroRange = MpuGyroRange::Dps500;
    c.accelRange = MpuAccelRange::G4;
    drv_line("begin", imu.begin(c));   // about 0.13 s
    fw_line("clock_after_begin", (uint8_t)imu.clockSource());
    regs("begun");

    _delay_ms(450);   // past the reset at 0.5 s
    regs("reset");
    drv_line("restore_after_reset", imu.restore(asleep));
    fw_line("asleep_after_reset", asleep);
    regs("restored");

    _delay_ms(450);   // off the bus from 1.0 s
    drv_line("restore_absent", imu.restore(asleep));
    fw_line("clock_after_absent", (uint8_t)imu.clockSource());
    fw_line("dlpf_after_absent", imu.dlpf());

    _delay_ms(300);   // back after 1.2 s
    drv_line("restore_back", imu.restore(asleep));
    fw_line("asleep_back", asleep);
    regs("back");
    fw_line("done", 1);
    fw_stop();
}
