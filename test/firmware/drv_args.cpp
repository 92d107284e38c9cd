// Argument checks, set-up states, bus clock set-up, and "a setting is stored
// only when its register write succeeded". One " name=VALUE" line per
// check; driver statuses by name, TWI statuses by number (the first line
// maps the names used).
// The scenario makes the part vanish from 0.8 s to 1.2 s (fault absent):
// the setters of the last block are called 0.6 s after the last begin(),
// which ends at about 0.27 s (two successful begin() of 130 ms each).
#include <avr/interrupt.h>

#include "drv_check.h"
#include "fw_support.h"
#include "mpu6050gravity/mpu6050.h"

static MPU6050Device imu;

static void tst(const char *key, TwiStatus st) { fw_line(key, (uint8_t)st); }

int main()
{
    fw_uart_begin(1000000);
    sei();
    uint8_t b[4] = {0, 0, 0, 0};
    Mpu6050Raw s;
    fw_kv("Ok", (uint8_t)TwiStatus::Ok);
    fw_kv("BadArgument", (uint8_t)TwiStatus::BadArgument);
    fw_kv("NotStarted", (uint8_t)TwiStatus::NotStarted);
    fw_newline();

    // Before anything is started.
    fw_line("twi_hw_before", twiLastHardwareStatus());
    tst("twi_before_begin", twiStartRead(0x68, 0x75, b, 1));
    tst("twi_blocking_before_begin", twiReadByte(0x68, 0x75, b[0]));
    drv_line("setter_before_begin", imu.setAccelRange(MpuAccelRange::G4));
    drv_line("read_before_begin", imu.readSample(s));
    drv_line("poll_before_begin", imu.pollSample(s));

    // Bus clock and pull-ups (datasheet 22.5.2: TWBR = (F_CPU/SCL - 16) / 2).
    twiBegin(TwiClock::Standard100kHz, true);
    fw_line("twbr_100k", TWBR);
    fw_line("twps_100k", TWSR & 3);
    fw_line("pullups_on", (PORTC >> 4) & 3);
    fw_line("bound1_100k", twiTimeoutBound_us(1));
    twiBegin(TwiClock::Fast400kHz, false);
    fw_line("twbr_400k", TWBR);
    fw_line("pullups_off", (PORTC >> 4) & 3);
    fw_line("bound1_400k", twiTimeoutBound_us(1));

    // TWI argument checks.
    tst("twi_read_len0", twiStartRead(0x68, 0x75, b, 0));
    tst("twi_read_null", twiStartRead(0x68, 0x75, nullptr, 2));
    tst("twi_write_null", twiStartWrite(0x68, 0x6B, nullptr, 1));
    tst("twi_addr_128", twiStartRead(0x80, 0x75, b, 1));
    tst("twi_write_len0_ok", twiWrite(0x68, 0x75, nullptr, 0));

    // Driver argument checks.
    drv_line("begin_addr_0x50", imu.begin(0x50, 0));
    Mpu6050Config c;
    c.dlpf = 7;
    drv_line("begin_dlpf7", imu.begin(c));
    drv_line("begin_100k", [] {
        Mpu6050Config k;
        k.busClock = TwiClock::Standard100kHz;
        return imu.begin(k);
    }());
    fw_line("twbr_after_begin_100k", TWBR);
    drv_line("read_100k", imu.readSample(s));
    fw_line("az_100k", s.az);
    drv_line("begin", imu.begin());
    fw_line("eicra_after_begin", EICRA & 3);   // rising edge, not low level
    fw_line("eimsk_after_begin", EIMSK & 1);   // still masked
    drv_line("dlpf7", imu.setDlpf(7));
    fw_line("dlpf_kept", imu.dlpf());
    drv_line("clock6", imu.setClockSource(static_cast<MpuClock>(6)));
    drv_line("fifo_slave_bits", imu.fifoBegin(0x01));
    drv_line("fifo_read_null", imu.readFifo(nullptr, 4));
    drv_line("poll_without_interrupt", imu.pollSample(s));

    // Settings stored only after a successful write: the part is absent
    // from 0.8 s to 1.2 s. Wait 0.6 s (Timer1, 16 us ticks), mark the time.
    TCCR1A = 0;
    TCCR1B = _BV(CS12);
    TCNT1 = 0;
    for (uint32_t g = 0; TCNT1 < 37500u && g < 8000000UL; ++g) {
    }
    fw_mark(1);
    const uint32_t period = imu.samplePeriod_us();
    drv_line("absent_accel", imu.setAccelRange(MpuAccelRange::G16));
    drv_line("absent_gyro", imu.setGyroRange(MpuGyroRange::Dps2000));
    drv_line("absent_dlpf", imu.setDlpf(0));
    drv_line("absent_div", imu.setSampleRateDivider(0));
    fw_line("twi_hw_absent", twiLastHardwareStatus());
    fw_line("kept_accel", (uint8_t)imu.accelRange());
    fw_line("kept_gyro", (uint8_t)imu.gyroRange());
    fw_line("kept_dlpf", imu.dlpf());
    fw_line("kept_div", imu.sampleRateDivider());
    fw_line("kept_period", (int32_t)(imu.samplePeriod_us() == period ? period : 0));
    fw_line("kept_lsb", imu.accelLsbPerG());
    fw_puts("done=1");
    fw_newline();
    fw_stop();
}
