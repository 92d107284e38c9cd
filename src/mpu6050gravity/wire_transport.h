// MPU6050Wire: the MPU-6050 over Arduino's Wire library, for sketches that
// already talk to other I2C devices through Wire on the same bus.
//
// Header-only and compiled only in Arduino builds (ARDUINO defined): it
// needs the core's Wire library. The library's own interrupt-driven TWI
// driver (twi_master.h, used by MPU6050Device and MPU6050Gravity) stays the
// default; the two cannot share a sketch, because both define the TWI
// interrupt vector (TWI_vect, __vector_24 on the ATmega328P):
//   - after this header, naming MPU6050Gravity, MPU6050Device, mpuStatusName
//     or a twi* function of twi_master.h is a compile error, "attempt to use
//     poisoned ..." (the #pragma below), instead of a link error;
//   - a sketch that includes <Wire.h> and uses MPU6050Gravity or
//     MPU6050Device without this header fails to link with
//     "multiple definition of `__vector_24'" (`__vector_39' on the Mega).
// What it shares with the driver: the register constants, Mpu6050Raw,
// Mpu6050Config, MpuStatus and the range enums of mpu6050.h (declarations
// only, so no driver code is linked in), and the unit conversions (the same
// exact formulas, re-implemented here inline for the same reason).
//
//     #include <Wire.h>
//     #include <MPU6050Gravity.h>
//     #include <mpu6050gravity/wire_transport.h>
//     MPU6050Wire mpu;                      // on Wire (or MPU6050Wire mpu(otherBus))
//     void setup() {
//       Wire.begin();                       // the sketch owns the bus
//       Wire.setClock(400000);              // if every device on it allows 400 kHz
//       if (mpu.begin() != MpuStatus::Ok) { ... }
//     }
//     void loop() {
//       Mpu6050Raw s;
//       if (mpu.readSample(s) == MpuStatus::Ok) { int16_t z = mpu.accelZ_mg(); }
//     }
//
// Blocking: every call returns when its Wire transaction has ended. Wire's own
// time-out (Wire.setWireTimeout(), Arduino AVR core 1.8.3 and later, Debian's
// 1.8.7 included) bounds each transaction: begin() sets it to
// MPU6050_WIRE_TIMEOUT_US with a TWI reset on expiry, for every device on the
// bus (Wire has one setting). Define MPU6050_WIRE_NO_TIMEOUT for an older core
// without it; then a stuck bus (SDA held low, a part that stretches SCL for
// ever) hangs the Wire call for ever, as it does for every Wire user there.
// No data-ready interrupt and no asynchronous reads: for those (and for
// MPU6050Gravity's 1 kHz pipeline), use the library's own driver.
//
// Sources: MPU-6000/MPU-6050 Product Specification rev 3.4 (PS), Register
// Map RM-MPU-6000A-00 rev 4.2 (RM); Arduino's Wire.h for the endTransmission()
// codes.
#ifndef MPU6050GRAVITY_WIRE_TRANSPORT_H
#define MPU6050GRAVITY_WIRE_TRANSPORT_H

#if defined(ARDUINO)

#include <stdint.h>
#include <avr/io.h>
#include <avr/pgmspace.h>
#include <util/delay.h>
#include <Wire.h>

// The whole library's declarations first: a later #include <MPU6050Gravity.h>
// is then an include-guarded no-op and never meets the poisoned names below.
#include "pipeline.h"
#include "self_test.h"

// Per-transaction bound given to Wire.setWireTimeout() by begin(), us. A
// 15-byte read at 100 kHz takes about 1.9 ms (19 bytes of 9 SCL periods plus
// START/STOP), so 5 ms leaves room for a slow bus without hiding a stuck one.
#ifndef MPU6050_WIRE_TIMEOUT_US
#define MPU6050_WIRE_TIMEOUT_US 5000ul
#endif

class MPU6050Wire {
public:
    explicit MPU6050Wire(TwoWire &bus = Wire)
        : bus_(bus), address_(MPU6050_ADDRESS_AD0_LOW), whoAmI_(0), lastRegValue_(0),
          lastWireError_(0), ready_(false), accelRange_(MpuAccelRange::G2),
          gyroRange_(MpuGyroRange::Dps250), dlpf_(0), divider_(0)
    {
        last_.ax = last_.ay = last_.az = last_.temp = last_.gx = last_.gy = last_.gz = 0;
    }

    // Bring the part up, as MPU6050Device::begin() does (RM 4.28, PS 6.1):
    // probe the address, DEVICE_RESET, wait 100 ms, check PWR_MGMT_1 ==
    // 0x40, WHO_AM_I, then (asleep) clock source, SIGNAL_PATH_RESET,
    // SMPLRT_DIV, CONFIG (DLPF), GYRO_CONFIG, ACCEL_CONFIG, INT_ENABLE = 0,
    // and wake last; wait 30 ms for the gyro to start. About 130 ms.
    // Sets Wire's time-out (see the top of this file).
    // Call Wire.begin() first: the sketch owns the bus. config.busClock and
    // config.internalPullups are not used here (Wire.setClock() sets the
    // clock for every device on the bus; Wire.begin() turns on the AVR's
    // internal pull-ups).
    // Returns Ok; NotReady (Wire.begin() was not called: TWI disabled);
    // InterruptsOff (Wire needs global interrupts); BadArgument (address
    // not 0x68/0x69, dlpf > 6, clock 6, reserved in RM 4.28); NoAck
    // (nothing answered at the address); Timeout (Wire's time-out
    // expired); ResetFailed (lastRegisterValue() has PWR_MGMT_1);
    // BadWhoAmI (whoAmI() has the value); DataNack or BusError
    // (lastWireError() has Wire's code). Nothing is kept on failure:
    // ready() is false and every other call returns NotReady.
    MpuStatus begin(uint8_t address = MPU6050_ADDRESS_AD0_LOW, uint8_t acceptIds = 0)
    {
        Mpu6050Config config;
        config.address = address;
        config.acceptIds = acceptIds;
        return begin(config);
    }

    MpuStatus begin(const Mpu6050Config &config)
    {
        ready_ = false;
        whoAmI_ = 0;
        if (!(TWCR & _BV(TWEN))) return MpuStatus::NotReady;
        if (!(SREG & _BV(SREG_I))) return MpuStatus::InterruptsOff;
        if ((config.address != MPU6050_ADDRESS_AD0_LOW && config.address != MPU6050_ADDRESS_AD0_HIGH) ||
            config.dlpf > 6 || (uint8_t)config.clock == 6 || (uint8_t)config.clock > 7) {
            return MpuStatus::BadArgument;
        }
#if !defined(MPU6050_WIRE_NO_TIMEOUT)
        bus_.setWireTimeout(MPU6050_WIRE_TIMEOUT_US, true);
        bus_.clearWireTimeoutFlag();
#endif
        address_ = config.address;
        // Probe with a one-byte read: SLA+R is answered by the part or not
        // (TWSR 0x40 / 0x48, ATmega328P datasheet Table 22-3), which tells
        // "nothing there" from "refused a byte" on every bus.
        MpuStatus st = probe();
        if (st != MpuStatus::Ok) return st;
        st = write(MPU6050_REG_PWR_MGMT_1, kDeviceReset);
        if (st != MpuStatus::Ok) return st;
        _delay_ms(100);   // DEVICE_RESET: the part needs about 100 ms (RM 4.28)
        uint8_t v = 0;
        st = read(MPU6050_REG_PWR_MGMT_1, &v, 1);
        if (st != MpuStatus::Ok) return st;
        if (v != kSleep) {   // reset value: asleep, internal clock (RM 3)
            lastRegValue_ = v;
            return MpuStatus::ResetFailed;
        }
        st = read(MPU6050_REG_WHO_AM_I, &whoAmI_, 1);
        if (st != MpuStatus::Ok) return st;
        if (!idAccepted(whoAmI_, config.acceptIds)) return MpuStatus::BadWhoAmI;
        const uint8_t clock = (uint8_t)config.clock;
        // Configure while asleep, wake last (as the driver does).
        if ((st = write(MPU6050_REG_PWR_MGMT_1, (uint8_t)(kSleep | clock))) != MpuStatus::Ok) return st;
        if ((st = write(MPU6050_REG_SIGNAL_PATH_RESET, 0x07)) != MpuStatus::Ok) return st;   // RM 4.26
        if ((st = write(MPU6050_REG_SMPLRT_DIV, config.sampleRateDivider)) != MpuStatus::Ok) return st;
        if ((st = write(MPU6050_REG_CONFIG, config.dlpf)) != MpuStatus::Ok) return st;
        if ((st = write(MPU6050_REG_GYRO_CONFIG, (uint8_t)config.gyroRange)) != MpuStatus::Ok) return st;
        if ((st = write(MPU6050_REG_ACCEL_CONFIG, (uint8_t)config.accelRange)) != MpuStatus::Ok) return st;
        if ((st = write(MPU6050_REG_INT_ENABLE, 0x00)) != MpuStatus::Ok) return st;
        if ((st = write(MPU6050_REG_PWR_MGMT_1, clock)) != MpuStatus::Ok) return st;
        _delay_ms(30);   // gyro start-up time (PS 6.1)
        accelRange_ = config.accelRange;
        gyroRange_ = config.gyroRange;
        dlpf_ = config.dlpf;
        divider_ = config.sampleRateDivider;
        ready_ = true;
        return MpuStatus::Ok;
    }

    // WHO_AM_I read by the last begin() (0 before; also set on BadWhoAmI).
    uint8_t whoAmI() const { return whoAmI_; }
    uint8_t address() const { return address_; }
    bool ready() const { return ready_; }
    // PWR_MGMT_1 behind the last ResetFailed.
    uint8_t lastRegisterValue() const { return lastRegValue_; }
    // Wire's code of the last failed transaction: endTransmission() 1 (too
    // long), 2 (address NACK), 3 (data NACK), 4 (other), 5 (time-out), or
    // 0x10 + bytes received for a short requestFrom(). 0: none yet.
    uint8_t lastWireError() const { return lastWireError_; }

    // Settings: each writes its register and is kept only when the write
    // succeeded. Ok, NotReady, BadArgument, or a bus error.
    MpuStatus setAccelRange(MpuAccelRange range)
    {
        MpuStatus st = writeReady(MPU6050_REG_ACCEL_CONFIG, (uint8_t)range, ((uint8_t)range & ~0x18u) == 0);
        if (st == MpuStatus::Ok) accelRange_ = range;
        return st;
    }
    MpuStatus setGyroRange(MpuGyroRange range)
    {
        MpuStatus st = writeReady(MPU6050_REG_GYRO_CONFIG, (uint8_t)range, ((uint8_t)range & ~0x18u) == 0);
        if (st == MpuStatus::Ok) gyroRange_ = range;
        return st;
    }
    // CONFIG.DLPF_CFG 0..6 (7 is reserved, RM 4.3: BadArgument).
    MpuStatus setDlpf(uint8_t config)
    {
        MpuStatus st = writeReady(MPU6050_REG_CONFIG, config, config <= 6);
        if (st == MpuStatus::Ok) dlpf_ = config;
        return st;
    }
    // SMPLRT_DIV 0..255 (RM 4.2).
    MpuStatus setSampleRateDivider(uint8_t divider)
    {
        MpuStatus st = writeReady(MPU6050_REG_SMPLRT_DIV, divider, true);
        if (st == MpuStatus::Ok) divider_ = divider;
        return st;
    }
    MpuAccelRange accelRange() const { return accelRange_; }
    MpuGyroRange gyroRange() const { return gyroRange_; }
    uint8_t dlpf() const { return dlpf_; }
    uint8_t sampleRateDivider() const { return divider_; }
    // Sample period, us (RM 4.2): gyro output rate 8 kHz at DLPF 0, else
    // 1 kHz, divided by 1 + SMPLRT_DIV: 125..256000.
    uint32_t samplePeriod_us() const { return (dlpf_ == 0 ? 125ul : 1000ul) * (1u + divider_); }

    // One 14-byte burst read of 0x3B..0x48 (one sampling instant: RM 3, the
    // data registers only update while the bus is idle), kept for the unit
    // getters. Ok, NotReady, or a bus error (out untouched).
    MpuStatus readSample(Mpu6050Raw &out)
    {
        if (!ready_) return MpuStatus::NotReady;
        uint8_t b[14];
        const MpuStatus st = read(MPU6050_REG_ACCEL_XOUT_H, b, 14);
        if (st != MpuStatus::Ok) return st;
        decode(b, out);
        last_ = out;
        return MpuStatus::Ok;
    }
    // 15-byte burst from INT_STATUS (0x3A, RM 4.17): Ok with a sample when
    // DATA_RDY_INT was set, NoData (out untouched) when it was not, so a
    // loop can poll for new samples without the INT pin. Reading INT_STATUS
    // clears it. A result equal in all seven words to the last sample read
    // is read again after the STOP, as MPU6050Device::readSampleIfReady()
    // does (mpu6050.h): the flag of a sample that came during the address
    // bytes, with the data it replaces. Bus time: 18 bytes, about 165 SCL
    // periods: 0.41 ms at 400 kHz, 1.65 ms at Wire's default 100 kHz, so
    // polling a 1 kHz part needs Wire.setClock(400000) (at 100 kHz a loop
    // of these calls sees at most about 600 samples a second).
    MpuStatus readSampleIfReady(Mpu6050Raw &out)
    {
        if (!ready_) return MpuStatus::NotReady;
        uint8_t b[15];
        const MpuStatus st = read(MPU6050_REG_INT_STATUS, b, 15);
        if (st != MpuStatus::Ok) return st;
        if (!(b[0] & MPU6050_INT_DATA_RDY)) return MpuStatus::NoData;
        Mpu6050Raw got;
        decode(b + 1, got);
        if (sameRaw(got, last_)) {
            const MpuStatus again = read(MPU6050_REG_ACCEL_XOUT_H, b + 1, 14);
            if (again != MpuStatus::Ok) return again;
            decode(b + 1, got);
        }
        out = got;
        last_ = got;
        return MpuStatus::Ok;
    }

    // Register access. Ok, NotReady, BadArgument (null buffer, length 0 or
    // above Wire's 32-byte buffer), or a bus error.
    MpuStatus readRegister(uint8_t reg, uint8_t &value) { return readRegisters(reg, &value, 1); }
    MpuStatus writeRegister(uint8_t reg, uint8_t value) { return writeReady(reg, value, true); }
    MpuStatus readRegisters(uint8_t reg, uint8_t *buffer, uint8_t length)
    {
        if (!ready_) return MpuStatus::NotReady;
        return read(reg, buffer, length);
    }

    // The factory self-test, as MPU6050Device::selfTest() runs it
    // (mpu6050.h, self_test.h): keep the part still; about 3 x (50 +
    // samples) ms. Ok with the verdict in out, BadArgument (samples 0),
    // BadWhoAmI (a clone: not an MPU-6050's self-test), NotReady, Timeout,
    // or a bus error (out untouched). The settings are
    // written back; lastSample() is kept.
    MpuStatus selfTest(Mpu6050SelfTest &out, uint16_t samples = 100)
    {
        if (!ready_) return MpuStatus::NotReady;
        if (whoAmI_ != MPU6050_WHO_AM_I_GENUINE) return MpuStatus::BadWhoAmI;   // as in MPU6050Device
        const Mpu6050Raw kept = last_;
        const MpuStatus st = mpuRunSelfTest(*this, out, samples);
        last_ = kept;
        return st;
    }

    // Units of the last sample read, rounded to nearest, halves away from zero.
    const Mpu6050Raw &lastSample() const { return last_; }
    int16_t accelX_mg() const { return accel_mg(last_.ax, accelRange_); }
    int16_t accelY_mg() const { return accel_mg(last_.ay, accelRange_); }
    int16_t accelZ_mg() const { return accel_mg(last_.az, accelRange_); }
    int32_t gyroX_cdps() const { return gyro_cdps(last_.gx, gyroRange_); }
    int32_t gyroY_cdps() const { return gyro_cdps(last_.gy, gyroRange_); }
    int32_t gyroZ_cdps() const { return gyro_cdps(last_.gz, gyroRange_); }
    int16_t temperature_cdegC() const { return temp_cdegC(last_.temp); }

    // counts * 1000 / (16384 >> AFS_SEL) mg (PS 6.2): -16000..16000.
    static int16_t accel_mg(int16_t counts, MpuAccelRange range)
    {
        return (int16_t)divRound((int32_t)counts * 1000, 16384u >> ((uint8_t)range >> 3));
    }
    // counts * 100 / (131, 65.5, 32.8, 16.4) centi-deg/s (PS 6.1): up to
    // +-199805 at +-2000 deg/s.
    static int32_t gyro_cdps(int16_t counts, MpuGyroRange range)
    {
        static const uint16_t lsbX10[4] PROGMEM = {1310u, 655u, 328u, 164u};
        return divRound((int32_t)counts * 1000, pgm_read_word(&lsbX10[((uint8_t)range >> 3) & 3u]));
    }
    // raw / 340 + 36.53 degC (RM 4.18) in centi-degC = (5 raw + 62101) / 17.
    static int16_t temp_cdegC(int16_t raw) { return (int16_t)divRound(5l * raw + 62101l, 17u); }

    // Name of a status, in flash, for Serial.print((const __FlashStringHelper *)...).
    // (mpuStatusName() lives in the driver's object file: not linkable here.)
    static const char *statusName(MpuStatus st)
    {
        switch (st) {
        case MpuStatus::Ok: return PSTR("Ok");
        case MpuStatus::NoData: return PSTR("NoData");
        case MpuStatus::NoAck: return PSTR("NoAck");
        case MpuStatus::BadWhoAmI: return PSTR("BadWhoAmI");
        case MpuStatus::ResetFailed: return PSTR("ResetFailed");
        case MpuStatus::DataNack: return PSTR("DataNack");
        case MpuStatus::BusError: return PSTR("BusError");
        case MpuStatus::Timeout: return PSTR("Timeout");
        case MpuStatus::Busy: return PSTR("Busy");
        case MpuStatus::NotReady: return PSTR("NotReady");
        case MpuStatus::BadArgument: return PSTR("BadArgument");
        case MpuStatus::CalibrationMismatch: return PSTR("CalibrationMismatch");
        case MpuStatus::InterruptsOff: return PSTR("InterruptsOff");
        case MpuStatus::NoHandler: return PSTR("NoHandler");
        case MpuStatus::Moved: return PSTR("Moved");
        case MpuStatus::BusTooSlow: return PSTR("BusTooSlow");
        }
        return PSTR("Unknown");
    }

private:
    static const uint8_t kDeviceReset = 0x80;   // PWR_MGMT_1.DEVICE_RESET (RM 4.28)
    static const uint8_t kSleep = 0x40;         // PWR_MGMT_1.SLEEP

    static int32_t divRound(int32_t num, uint16_t den)
    {
        return num >= 0 ? (num + den / 2) / den : -((-num + den / 2) / den);
    }
    static void decode(const uint8_t *b, Mpu6050Raw &out)
    {
        // Big-endian pairs, register order (RM 4.17-4.19).
        out.ax = (int16_t)((uint16_t)b[0] << 8 | b[1]);
        out.ay = (int16_t)((uint16_t)b[2] << 8 | b[3]);
        out.az = (int16_t)((uint16_t)b[4] << 8 | b[5]);
        out.temp = (int16_t)((uint16_t)b[6] << 8 | b[7]);
        out.gx = (int16_t)((uint16_t)b[8] << 8 | b[9]);
        out.gy = (int16_t)((uint16_t)b[10] << 8 | b[11]);
        out.gz = (int16_t)((uint16_t)b[12] << 8 | b[13]);
    }
    static bool idAccepted(uint8_t id, uint8_t acceptIds)
    {
        if (id == MPU6050_WHO_AM_I_GENUINE) return true;
        if (id == 0x70) return (acceptIds & MPU6050_ACCEPT_ID_0x70) != 0;
        if (id == 0x72) return (acceptIds & MPU6050_ACCEPT_ID_0x72) != 0;
        if (id == 0x98) return (acceptIds & MPU6050_ACCEPT_ID_0x98) != 0;
        return false;
    }
    bool timedOut()
    {
#if !defined(MPU6050_WIRE_NO_TIMEOUT)
        if (bus_.getWireTimeoutFlag()) {
            bus_.clearWireTimeoutFlag();
            return true;
        }
#endif
        return false;
    }
    // endTransmission() codes (Wire.h): 0 ok, 1 too long, 2 address NACK,
    // 3 data NACK, 4 other error, 5 time-out.
    MpuStatus fromWire(uint8_t code)
    {
        if (code == 0) return MpuStatus::Ok;
        lastWireError_ = code;
        timedOut();
        switch (code) {
        case 1: return MpuStatus::BadArgument;
        case 2: return MpuStatus::NoAck;
        case 3: return MpuStatus::DataNack;
        case 5: return MpuStatus::Timeout;
        default: return MpuStatus::BusError;
        }
    }
    // The request came back short: a time-out, or nobody answered SLA+R.
    MpuStatus shortRead(uint8_t got)
    {
        while (bus_.available()) bus_.read();
        lastWireError_ = (uint8_t)(0x10 + got);
        return timedOut() ? MpuStatus::Timeout : MpuStatus::NoAck;
    }
    MpuStatus probe()
    {
        const uint8_t got = bus_.requestFrom(address_, (uint8_t)1);
        if (got != 1) return shortRead(got);
        bus_.read();
        return MpuStatus::Ok;
    }
    MpuStatus write(uint8_t reg, uint8_t value)
    {
        bus_.beginTransmission(address_);
        bus_.write(reg);
        bus_.write(value);
        return fromWire(bus_.endTransmission());
    }
    MpuStatus writeReady(uint8_t reg, uint8_t value, bool valid)
    {
        if (!ready_) return MpuStatus::NotReady;
        if (!valid) return MpuStatus::BadArgument;
        return write(reg, value);
    }
    // Register pointer write, repeated START, read (RM 9.3 burst read).
    MpuStatus read(uint8_t reg, uint8_t *buffer, uint8_t length)
    {
        if (!buffer || length == 0 || length > BUFFER_LENGTH) return MpuStatus::BadArgument;
        bus_.beginTransmission(address_);
        bus_.write(reg);
        const MpuStatus st = fromWire(bus_.endTransmission(false));
        if (st != MpuStatus::Ok) return st;
        const uint8_t got = bus_.requestFrom(address_, length);
        if (got != length) return shortRead(got);
        for (uint8_t i = 0; i < length; ++i) buffer[i] = (uint8_t)bus_.read();
        return MpuStatus::Ok;
    }

    TwoWire &bus_;
    uint8_t address_;
    uint8_t whoAmI_;
    uint8_t lastRegValue_;
    uint8_t lastWireError_;
    bool ready_;
    MpuAccelRange accelRange_;
    MpuGyroRange gyroRange_;
    uint8_t dlpf_;
    uint8_t divider_;
    Mpu6050Raw last_;
};

// The library's own TWI driver and Wire both define the TWI interrupt
// vector: from here on these names are errors, not a link failure later.
// With Wire, use MPU6050Wire.
#pragma GCC poison MPU6050Gravity MPU6050Device mpuStatusName
#pragma GCC poison twiBegin twiEnd twiStartWrite twiStartRead twiWrite twiRead twiWriteByte twiReadByte

#endif  // ARDUINO

#endif
