// InvenSense MPU-6050 driver on the interrupt-driven TWI master.
//
// Sources: MPU-6000/MPU-6050 Product Specification rev 3.4 (PS) and
// Register Map and Descriptions RM-MPU-6000A-00 rev 4.2 (RM); register
// numbers below are the RM's.
//
// Raw counts are stored as the part gives them (int16, big-endian on the
// bus); conversion to units is separate, integer-only and rounded to the
// nearest value, halves away from zero.
//
// Typical use (blocking):
//     MPU6050Device imu;
//     if (imu.begin() != MpuStatus::Ok) { ...imu.whoAmI()... }
//     Mpu6050Raw s;
//     if (imu.readSample(s) == MpuStatus::Ok) { int16_t z = imu.accelZ_mg(); }
// Interrupt-driven (INT pin on MPU6050_INT_PIN: Arduino pin 2, 7 on the
// Leonardo and Micro):
//     MPU6050_DATA_READY_ISR(imu)          // once, at file scope
//     imu.enableDataReadyInterrupt(MpuIntMode::AutoRead);
//     loop: if (imu.pollSample(s) == MpuStatus::Ok) { ... }
#ifndef MPU6050GRAVITY_MPU6050_H
#define MPU6050GRAVITY_MPU6050_H

#include <stdint.h>
#include <string.h>
#include <avr/interrupt.h>

#include "mpu6050gravity/twi_master.h"

struct Mpu6050SelfTest;   // mpu6050gravity/self_test.h

// 7-bit bus addresses (PS 9.2): AD0 low / high.
#define MPU6050_ADDRESS_AD0_LOW 0x68
#define MPU6050_ADDRESS_AD0_HIGH 0x69

// The Arduino pin the INT wire goes to by default (Mpu6050Config::intPin):
// pin 2 (INT0 on the UNO and Nano, INT4 on the Mega), pin 7 (INT6) on the
// ATmega32U4 (Leonardo, Micro), whose pins 2 and 3 are SDA and SCL.
#ifdef __AVR_ATmega32U4__
#define MPU6050_INT_PIN 7
#else
#define MPU6050_INT_PIN 2
#endif

// Register addresses (RM chapter 3, register map table).
enum Mpu6050Register : uint8_t {
    MPU6050_REG_SMPLRT_DIV = 0x19,
    MPU6050_REG_CONFIG = 0x1A,
    MPU6050_REG_GYRO_CONFIG = 0x1B,
    MPU6050_REG_ACCEL_CONFIG = 0x1C,
    MPU6050_REG_FIFO_EN = 0x23,
    MPU6050_REG_INT_PIN_CFG = 0x37,
    MPU6050_REG_INT_ENABLE = 0x38,
    MPU6050_REG_INT_STATUS = 0x3A,
    MPU6050_REG_ACCEL_XOUT_H = 0x3B,
    MPU6050_REG_TEMP_OUT_H = 0x41,
    MPU6050_REG_GYRO_XOUT_H = 0x43,
    MPU6050_REG_SIGNAL_PATH_RESET = 0x68,
    MPU6050_REG_USER_CTRL = 0x6A,
    MPU6050_REG_PWR_MGMT_1 = 0x6B,
    MPU6050_REG_PWR_MGMT_2 = 0x6C,
    MPU6050_REG_FIFO_COUNTH = 0x72,
    MPU6050_REG_FIFO_R_W = 0x74,
    MPU6050_REG_WHO_AM_I = 0x75
};

// WHO_AM_I of a genuine MPU-6050 (RM 4.32).
#define MPU6050_WHO_AM_I_GENUINE 0x68
// Opt-in bits for begin()'s acceptIds: also accept these clone/relative IDs.
#define MPU6050_ACCEPT_ID_0x70 0x01   // MPU-6500 and clones
#define MPU6050_ACCEPT_ID_0x72 0x02
#define MPU6050_ACCEPT_ID_0x98 0x04
#define MPU6050_ACCEPT_ANY_CLONE 0x07

// FIFO_EN sources (RM 4.7); FIFO frames hold them in register order.
#define MPU6050_FIFO_TEMP 0x80
#define MPU6050_FIFO_GYRO_X 0x40
#define MPU6050_FIFO_GYRO_Y 0x20
#define MPU6050_FIFO_GYRO_Z 0x10
#define MPU6050_FIFO_ACCEL 0x08
#define MPU6050_FIFO_GYRO (MPU6050_FIFO_GYRO_X | MPU6050_FIFO_GYRO_Y | MPU6050_FIFO_GYRO_Z)
#define MPU6050_FIFO_CAPACITY 1024u

// INT_STATUS bits (RM 4.17).
#define MPU6050_INT_DATA_RDY 0x01
#define MPU6050_INT_FIFO_OFLOW 0x10

// Completed AutoRead samples held for pollSample() (a power of two).
#define MPU6050_SAMPLE_QUEUE 4

// Every driver call ends with one of these.
enum class MpuStatus : uint8_t {
    Ok = 0,
    NoData,               // not an error: no new sample since the last one taken
    NoAck,                // no device acknowledged the address (nothing there, or wrong AD0)
    BadWhoAmI,            // WHO_AM_I not accepted; whoAmI() returns the value read
    ResetFailed,          // PWR_MGMT_1 was not 0x40 after DEVICE_RESET; lastRegisterValue() has it
    DataNack,             // the device refused a register or data byte
    BusError,             // TWI bus error, arbitration lost or unexpected TWI state
                          // (lastTwiStatus() / twiLastHardwareStatus() say which)
    Timeout,              // a transaction did not finish within its bound
    Busy,                 // the bus is busy with another transaction; nothing was done
    NotReady,             // begin() has not succeeded yet
    BadArgument,          // a parameter out of its documented range; nothing was written
    CalibrationMismatch,  // the calibration was taken at other full-scale ranges
    InterruptsOff,        // a blocking call with global interrupts disabled
    NoHandler,            // the INT pin's interrupt vector has no handler (MPU6050_DATA_READY_ISR,
                          // MPU6050_DATA_READY_ISR_PIN3, or attachInterrupt() defines one)
    Moved,                // calibrate(): the sensor turned while the samples were taken (a gyro
                          // reading more than MPU6050_CALIBRATION_STILL_DPS off the first);
                          // the calibration it had is kept
    BusTooSlow            // MPU6050Gravity::begin(): the sample rate asks more of the bus than it
                          // carries (a 14-byte read per sample: 0.45 ms at 400 kHz, 1.6 ms at
                          // 100 kHz); a larger SMPLRT_DIV or the 400 kHz bus. Nothing was written
};

// Name of a status ("Ok", "NoAck", ...), a string in flash (PROGMEM) for
// printing with e.g. Serial.print((const __FlashStringHelper *)p).
const char *mpuStatusName(MpuStatus status);

// ACCEL_CONFIG.AFS_SEL[4:3] bit patterns (RM 4.5); LSB per g: 16384 >> index.
enum class MpuAccelRange : uint8_t { G2 = 0x00, G4 = 0x08, G8 = 0x10, G16 = 0x18 };
// GYRO_CONFIG.FS_SEL[4:3] bit patterns (RM 4.4); LSB per deg/s: 131, 65.5, 32.8, 16.4.
enum class MpuGyroRange : uint8_t { Dps250 = 0x00, Dps500 = 0x08, Dps1000 = 0x10, Dps2000 = 0x18 };
// PWR_MGMT_1.CLKSEL[2:0] (RM 4.28). PllGyroX is the recommended source.
enum class MpuClock : uint8_t {
    Internal8MHz = 0, PllGyroX = 1, PllGyroY = 2, PllGyroZ = 3,
    PllExt32k = 4, PllExt19M = 5, Stopped = 7
};

// What handleDataReady() does on each data-ready interrupt.
enum class MpuIntMode : uint8_t {
    CountOnly = 0,   // count it (dataReadyCount()); the main loop reads as it likes
    AutoRead = 1     // count it and start the non-blocking 14-byte burst read
};

// The axis that points up at rest, for calibrate(). Auto: the one the
// reading points along (calibrate() finds it); None: no axis (what
// calibrationUp() says when Auto found none).
enum class MpuAxis : uint8_t { XPlus, XMinus, YPlus, YMinus, ZPlus, ZMinus, Auto, None };

// calibrate(Auto)'s tolerance on every axis, mg, between the mean reading
// and 1 g along the up axis (0 on the others): about the zero-g offset the
// part may have (PS 6.2: +-50 mg X and Y, +-80 mg Z initially, up to +-35
// and +-60 mg more over 0..70 degC) with the 3 % sensitivity tolerance on
// the up axis. A reading further off is a tilted board (125 mg: 7.2 deg),
// not an offset; a part at the far end of its Z offset range, flat, may
// be taken as tilted too, and then keeps its factory offset.
static const uint16_t MPU6050_LEVEL_TOLERANCE_MG = 125;

// calibrate()'s stillness test, deg/s: every gyro reading within this of
// the first one, on each axis. The part's noise is 0.05 deg/s rms (PS 6.1,
// DLPF 2): over 512 samples a reading strays about 0.2 deg/s; a hand
// holding the board, or a board set down, turns it by several deg/s. A
// board turned during the calibration would keep the rate it turned at as
// its gyro bias: 20 deg/s of bias left the roll of a pipeline 10 deg off
// for good (the filter's time constant times the bias), and it never
// looked still again to track the bias away. A turn at one steady rate for
// the whole calibration does not stray and cannot be told from a bias.
static const uint16_t MPU6050_CALIBRATION_STILL_DPS = 5;

// One sampling instant, 0x3B..0x48 (RM 4.17-4.19): raw counts.
struct Mpu6050Raw {
    int16_t ax, ay, az;   // accelerometer, LSB per g by the accel range
    int16_t temp;         // temperature, T[degC] = temp / 340 + 36.53
    int16_t gx, gy, gz;   // gyroscope, LSB per deg/s by the gyro range
};

// d = s, field by field: avr-gcc turns a struct assignment into a byte loop
// (about 100 cycles for these 14 bytes), the seven word moves take about
// half. For per-sample paths; the same result as d = s.
inline void copyRaw(Mpu6050Raw &d, const Mpu6050Raw &s)
{
    d.ax = s.ax;
    d.ay = s.ay;
    d.az = s.az;
    d.temp = s.temp;
    d.gx = s.gx;
    d.gy = s.gy;
    d.gz = s.gz;
}

// All seven words equal. A real part never repeats them from one sample to
// the next (noise), so an equal pair is one sample read twice, or a frozen
// part.
// (The seven words fill the 14 bytes: a byte compare is the same test.)
static_assert(sizeof(Mpu6050Raw) == 14, "Mpu6050Raw: seven int16 words, no padding");
inline bool sameRaw(const Mpu6050Raw &a, const Mpu6050Raw &b)
{
    return memcmp(&a, &b, sizeof a) == 0;
}

// At-rest calibration, in counts at the ranges it was taken at. Save and
// restore it as a whole (e.g. to EEPROM). samples == 0 means "none".
struct Mpu6050Calibration {
    int16_t accelOffset[3];   // mean - expected gravity (+-1 g on the up axis), X, Y, Z
    int16_t gyroBias[3];      // mean at rest, X, Y, Z
    MpuAccelRange accelRange;
    MpuGyroRange gyroRange;
    uint16_t samples;         // number of samples averaged (0: no calibration)
};

// Settings for begin(). The defaults: 0x68, genuine ID only, +-2 g,
// +-250 deg/s, DLPF 3 (44 Hz accel / 42 Hz gyro), divider 9 (100 Hz),
// PLL clock from the X gyro, TWI at 400 kHz, internal pull-ups off.
struct Mpu6050Config {
    uint8_t address;
    uint8_t acceptIds;            // MPU6050_ACCEPT_ID_* bits
    MpuAccelRange accelRange;
    MpuGyroRange gyroRange;
    uint8_t dlpf;                 // 0..6
    uint8_t sampleRateDivider;    // 0..255
    MpuClock clock;
    TwiClock busClock;
    bool internalPullups;
    // The Arduino pin the INT wire goes to: 2 (INT0 on the UNO and Nano,
    // INT4 on the Mega) or 3 (INT1, INT5); on the ATmega32U4 (Leonardo,
    // Micro) 7 (INT6) only, pins 2 and 3 being SDA and SCL there. Or 0: INT
    // not wired (no AVR interrupt is armed: samples are polled,
    // startPolledRead()). Anything else: BadArgument. [MPU6050_INT_PIN: 2,
    // or 7 on the ATmega32U4]
    uint8_t intPin;
    __attribute__((always_inline)) constexpr Mpu6050Config()
        : address(MPU6050_ADDRESS_AD0_LOW), acceptIds(0), accelRange(MpuAccelRange::G2),
          gyroRange(MpuGyroRange::Dps250), dlpf(3), sampleRateDivider(9),
          clock(MpuClock::PllGyroX), busClock(TwiClock::Fast400kHz), internalPullups(false), intPin(MPU6050_INT_PIN) {}
};

class MPU6050Device {
public:
    // constexpr and every byte zero: a global device needs neither
    // constructor code nor initial data in flash (it is placed with the
    // zeroed variables); begin() sets what it needs. (The poll time-out is
    // stored relative to its default for that reason.)
    constexpr MPU6050Device()
        : address_(0), acceptIds_(0), whoAmI_(0), lastRegValue_(0), ready_(false),
          lastTwi_(TwiStatus::Ok), accelRange_(MpuAccelRange::G2), gyroRange_(MpuGyroRange::Dps250),
          dlpf_(0), divider_(0), pwrMgmt1_(0), clock_(MpuClock::Internal8MHz), fifoFrame_(0),
          fifoOverflowSeen_(false), intMask_(0), calUp_(MpuAxis::XPlus), pollTimeoutX_(0), calibration_(), last_(), intMode_(0),
          readPending_(false), fifoReadOk_(false), queueHead_(0), queueCount_(0), asyncError_(TwiStatus::Ok), drdyCount_(0),
          overrunCount_(0), droppedCount_(0), completedCount_(0), errorCount_(0), pollStatus_(0), readKind_(0),
          burstDeferred_(false), healthState_(0), healthStatus_(TwiStatus::Ok), healthBuf_(), queue_()
    {
    }

    // Start the TWI master and bring the part up (RM 4.28, PS 9):
    // DEVICE_RESET, wait 100 ms, check PWR_MGMT_1 == 0x40, WHO_AM_I,
    // clock source, SIGNAL_PATH_RESET, SMPLRT_DIV, CONFIG (DLPF), ranges,
    // interrupts off, then clear SLEEP (wake last) and wait 30 ms for the
    // gyro to start (PS 6.1 start-up time). Also puts the AVR's interrupt
    // of the INT wire's pin (Mpu6050Config::intPin: INT0 or INT1, INT4 or
    // INT5 on the Mega) in rising-edge mode, still masked, so it never sits
    // in the low-level reset mode (INT6 on the ATmega32U4).
    // Returns Ok, NoAck (nothing at the address: returns after the first
    // transaction, within twiTimeoutBound_us(1)), BadWhoAmI (whoAmI() has
    // the value), ResetFailed, BadArgument (dlpf > 6, address not 0x68/0x69,
    // intPin not 0, 2 or 3; not 0 or 7 on the ATmega32U4),
    // DataNack, BusError, Timeout, InterruptsOff (global interrupts must be
    // on). Takes about 130 ms when the part answers.
    MpuStatus begin(uint8_t address = MPU6050_ADDRESS_AD0_LOW, uint8_t acceptIds = 0);
    MpuStatus begin(const Mpu6050Config &config);

    // Re-initialise after a fault without DEVICE_RESET and without
    // re-calibrating: WHO_AM_I must be accepted (by begin()'s acceptIds),
    // PWR_MGMT_1 is read (wasAsleep: SLEEP was set, e.g. the part reset
    // itself to its 0x40 default, RM 4.28), then begin()'s configuration is
    // written again (clock, SIGNAL_PATH_RESET, SMPLRT_DIV, CONFIG, ranges,
    // INT_PIN_CFG, INT_ENABLE = 0, wake). The calibration is kept; the
    // data-ready interrupt is left off (enableDataReadyInterrupt() again);
    // the FIFO is not restarted. It does not wait for the gyro start-up
    // (PS 6.1: 30 ms after waking): when wasAsleep, the caller must not
    // trust samples of the next 30 ms. At most 11 blocking transactions of
    // twiTimeoutBound_us(1) each: 8.0 ms at 400 kHz (15.4 ms at 100 kHz)
    // when every one times out; about 0.6 ms in the simulator when the part
    // answers, the first NACK ends it within one bound. Returns Ok, NotReady (begin()
    // never succeeded), BadArgument (config), BadWhoAmI
    // (lastRegisterValue() has the ID read), or a bus error.
    MpuStatus restore(const Mpu6050Config &config, bool &wasAsleep);
    // The same with the settings the driver last wrote successfully (clock
    // source, divider, DLPF, ranges: begin()'s unless changed since by the
    // setters), so the caller need not keep a copy of its configuration.
    MpuStatus restore(bool &wasAsleep);
    // true when begin()'s acceptIds accept this WHO_AM_I value.
    bool acceptsId(uint8_t id) const;
    // PWR_MGMT_1 as the driver last wrote it (0x01 after begin(): PLL on
    // the X gyro, awake): a different value read back means the part was
    // reset or reconfigured behind the driver's back.
    uint8_t expectedPwrMgmt1() const { return pwrMgmt1_; }
    // true while an AutoRead burst, a startPolledRead() poll (its INT_STATUS
    // read and the burst it starts), startHealthRead()'s reads or a FIFO
    // read is in flight.
    bool readPending() const { return readPending_; }
    // false when begin() was told the INT wire is not there (intPin 0).
    bool intWired() const { return intMask_ != 0; }
    // Completed AutoRead samples waiting for pollSample() (0..MPU6050_SAMPLE_QUEUE):
    // one volatile byte, a cheap test before the full pollSample().
    uint8_t queuedSamples() const { return queueCount_; }
    // true when an AutoRead burst failed and pollSample() has not reported
    // it yet (one volatile byte, for the same kind of test).
    bool asyncErrorPending() const { return asyncError_ != TwiStatus::Ok; }
    // End an AutoRead burst in flight now (TWI abort): pollSample() then
    // reports Timeout once (healthReadResult(), for startHealthRead()'s
    // reads; a pulse deferred behind them then starts its burst). Nothing
    // happens when none is running.
    void abortRead();

    // WHO_AM_I as read by the last begin() (0 before; also set on BadWhoAmI).
    uint8_t whoAmI() const { return whoAmI_; }
    // The bus address begin() was given (0 before begin()).
    uint8_t address() const { return address_; }
    bool ready() const { return ready_; }
    // Register value behind the last ResetFailed.
    uint8_t lastRegisterValue() const { return lastRegValue_; }
    // TWI status behind the last bus-level error (DataNack, BusError, ...).
    TwiStatus lastTwiStatus() const { return lastTwi_; }

    // Settings: each writes its register and is stored only when the write
    // succeeded. Return Ok, NotReady, BadArgument, or a bus error.
    MpuStatus setAccelRange(MpuAccelRange range);
    MpuStatus setGyroRange(MpuGyroRange range);
    MpuStatus setDlpf(uint8_t config);                 // CONFIG.DLPF_CFG 0..6 (7 reserved: BadArgument)
    MpuStatus setSampleRateDivider(uint8_t divider);   // SMPLRT_DIV 0..255
    MpuStatus setClockSource(MpuClock clock);          // keeps SLEEP as it is
    MpuStatus setSleep(bool asleep);                   // PWR_MGMT_1.SLEEP
    MpuAccelRange accelRange() const { return accelRange_; }
    MpuGyroRange gyroRange() const { return gyroRange_; }
    uint8_t dlpf() const { return dlpf_; }
    uint8_t sampleRateDivider() const { return divider_; }
    MpuClock clockSource() const { return clock_; }

    // Sample period in microseconds (RM 4.2): the gyro output rate is
    // 8 kHz with DLPF 0 (and 7), 1 kHz with DLPF 1..6; the sample rate is
    // that divided by 1 + SMPLRT_DIV. Range 125 us (DLPF 0, divider 0) to
    // 256000 us (DLPF 1..6, divider 255). Exact (an integer in every case).
    uint32_t samplePeriod_us() const;
    // LSB per g of the current accel range: 16384, 8192, 4096, 2048.
    uint16_t accelLsbPerG() const;

    // Blocking 14-byte burst read of 0x3B..0x48: one TWI transaction, so one
    // sampling instant (RM 3: the user-facing registers are updated only
    // while the bus is idle). Stores it for the unit getters. Returns Ok,
    // NotReady, Busy (auto-read in flight), or a bus error.
    MpuStatus readSample(Mpu6050Raw &out);
    // Same, minus the calibration (correct()): Ok or CalibrationMismatch too.
    MpuStatus readSampleCorrected(Mpu6050Raw &out);
    // 15-byte burst from INT_STATUS (0x3A): Ok with a sample when
    // DATA_RDY_INT was set, NoData (out untouched) when it was not. Reading
    // INT_STATUS clears it; a FIFO overflow flag seen here is kept for
    // readFifoOverflow(), not lost. A sample that comes while the burst's
    // address bytes are on the bus sets DATA_RDY_INT before it is read, but
    // its data reach the registers only after the STOP (they are updated
    // while the bus is idle): the burst then returns the flag with the
    // previous sample. So a result equal in all seven words to the last
    // sample read (sameRaw) is read again, 14 bytes after the STOP, and
    // that second read is what out gets (on a frozen part, the same again;
    // if it fails, its error, out untouched).
    MpuStatus readSampleIfReady(Mpu6050Raw &out);
    // Subtract the calibration from a raw sample, saturating at the int16
    // limits. Ok (also when there is no calibration: samples == 0), or
    // CalibrationMismatch (sample untouched) when the current ranges differ
    // from those of the calibration.
    MpuStatus correct(Mpu6050Raw &sample) const;
    // The same correction into two arrays (X, Y, Z) for the per-sample
    // path, which wants axes as arrays: accel and gyro get the corrected
    // counts (the raw ones, and CalibrationMismatch, when the ranges
    // differ), temperature is left out. Same status as correct().
    MpuStatus correctAxes(const Mpu6050Raw &sample, int16_t accel[3], int16_t gyro[3]) const;

    // Register access (blocking). Ok, NotReady, BadArgument (null buffer),
    // or a bus error.
    MpuStatus readRegister(uint8_t reg, uint8_t &value);
    MpuStatus writeRegister(uint8_t reg, uint8_t value);
    MpuStatus readRegisters(uint8_t reg, uint8_t *buffer, uint8_t length);

    // ---- data-ready interrupt (RM 4.15 INT_PIN_CFG, 4.16 INT_ENABLE) ----
    // INT_PIN_CFG = 0x00: active high, push-pull, 50 us pulse, status
    // cleared only by reading INT_STATUS. A pulse (not a latched level) so
    // one missed read never stops later interrupts, and a rising edge per
    // sample; INT_STATUS is left to be read on purpose so a FIFO overflow
    // flag is not cleared by the data reads. INT_ENABLE = DATA_RDY_EN.
    // AVR side: INT0 on PD2 (UNO pin 2), rising edge (EICRA ISC01:0 = 3),
    // never the low-level reset mode; on the ATmega2560 pin 2 is INT4
    // (EICRB ISC41:0 = 3). With Mpu6050Config::intPin = 3: INT1 on PD3
    // (ISC11:0), INT5 on PE5 (ISC51:0). On the ATmega32U4: INT6 on PE6
    // (pin 7, EICRB ISC61:0). The vector is yours to define,
    // once, with MPU6050_DATA_READY_ISR(device) (MPU6050_INT_PIN) or
    // MPU6050_DATA_READY_ISR_PIN3(device), or call handleDataReady() from
    // your own handler (e.g. attachInterrupt(digitalPinToInterrupt(MPU6050_INT_PIN), f,
    // RISING)). With intPin 0 no AVR interrupt is armed and no handler is
    // needed: the part still sets DATA_RDY_INT for polls, and
    // dataReadyCount() stays 0. Resets the counters. Ok, NotReady,
    // NoHandler (the pin's vector is not defined in the program: its first
    // edge would reset the board; nothing written), or a bus error.
    MpuStatus enableDataReadyInterrupt(MpuIntMode mode);
    // INT_ENABLE = 0 and the AVR interrupt masked. Ok, NotReady, bus error.
    MpuStatus disableDataReadyInterrupt();
    // Call from the INT pin's interrupt only: counts, and in AutoRead mode
    // starts the burst read (or counts an overrun if one is still running
    // or the bus is busy).
    void handleDataReady();
    // Main-loop side of AutoRead: Ok with the oldest sample not yet taken
    // (stored for the getters too), NoData when there is none, or the error
    // of a failed burst read (Timeout, BusError, DataNack, NoAck), reported
    // once. Completed samples wait in a queue of MPU6050_SAMPLE_QUEUE, so a
    // main loop that is late by a few sample periods (printing a line, say)
    // still gets every sample, in order; past that the oldest is dropped
    // and counted (droppedCount()).
    // While a read is pending each call counts one check for the time-out:
    // after setPollTimeout() checks (default 2000) it is aborted (Timeout).
    MpuStatus pollSample(Mpu6050Raw &out);
    // AutoRead without the data-ready pulse (INT not wired): start one poll
    // on the interrupt-driven TWI and return at once, so the CPU is free
    // while the bytes shift. The poll is a 1-byte read of INT_STATUS (RM
    // 4.18, which clears it); when DATA_RDY_INT was set, its completion
    // interrupt starts the 14-byte burst into the queue, as a pulse would,
    // and pollSample() takes the sample (dataReadyCount() does not count it:
    // that counts pulses). Two transactions, not one 15-byte burst from
    // INT_STATUS: a sample that comes during the status read's address bytes
    // sets the flag at once but reaches the data registers only after the
    // STOP (they are updated while the bus is idle), which a burst started
    // after that STOP reads. A sample that comes in the few microseconds
    // between the two transactions is read by this burst and flagged again
    // for the next poll, which then reads it a second time (the sample
    // before it was overwritten unread): a poll late by a whole period, not
    // a schedule of a few polls a period, runs into that.
    // A FIFO overflow flag seen in INT_STATUS is kept for
    // readFifoOverflow(). A failed read is reported by pollSample(), once:
    // take that before starting the next poll (a failure not yet taken is
    // replaced by the next one's).
    // Ok (started), NotReady, BadArgument (AutoRead not enabled: the queue
    // is AutoRead's), Busy (a read in flight, or the bus held).
    MpuStatus startPolledRead();
    // The health check's two registers without waiting for the bus:
    // WHO_AM_I (RM 4.32) and PWR_MGMT_1 (RM 4.28, 0x40 after a reset), two
    // 1-byte reads on the interrupt-driven TWI, the second started by the
    // first's completion (about 0.2 ms of a 400 kHz bus, 0.8 ms at 100 kHz).
    // A data-ready pulse meanwhile starts its burst when they end: no
    // overrun, the sample is read late within its period. Ok (started:
    // readPending() until they end), NotReady, Busy (a read in flight).
    MpuStatus startHealthRead();
    // The reads of startHealthRead(), once they have ended (reported once):
    // Ok with whoAmI and pwrMgmt1 as read, or the bus error they ended with
    // (a time-out counts as in pollSample()); Busy while they run; NoData
    // when none was started.
    MpuStatus healthReadResult(uint8_t &whoAmI, uint8_t &pwrMgmt1);
    void setPollTimeout(uint16_t maxChecks) { pollTimeoutX_ = maxChecks ^ kDefaultPollTimeout; }
    uint16_t pollTimeout() const { return pollTimeoutX_ ^ kDefaultPollTimeout; }
    // Counters since enableDataReadyInterrupt() (wrap at 65536):
    uint16_t dataReadyCount() const;   // interrupts seen
    uint16_t overrunCount() const;     // interrupts that found a burst or FIFO read still pending / the bus busy:
                                       // sample not read (a pulse during a poll's INT_STATUS read is not counted:
                                       // that poll or the next reads its sample; nor the first during the
                                       // health check's reads: its burst follows them)
    uint16_t droppedCount() const;     // completed samples pushed out of the full queue before pollSample() took them
    uint16_t completedCount() const;   // burst reads completed Ok
    uint16_t errorCount() const;       // burst reads and polls (startPolledRead) that ended in error

    // ---- FIFO (RM 4.7 FIFO_EN, 4.27 USER_CTRL, 4.30-4.31) ----
    // Select the sources (MPU6050_FIFO_* bits; others: BadArgument), reset
    // the FIFO and enable it. Frame size: fifoFrameSize() bytes per sample.
    MpuStatus fifoBegin(uint8_t sources);
    MpuStatus fifoStop();                          // USER_CTRL.FIFO_EN = 0, FIFO_EN = 0
    MpuStatus fifoReset();                         // empty it, keep it running
    MpuStatus readFifoCount(uint16_t &bytes);      // FIFO_COUNTH/L: 0..1024
    MpuStatus readFifo(uint8_t *buffer, uint8_t length);   // pop length bytes from FIFO_R_W
    // The same two reads without waiting for the bus: the transfer runs on
    // the TWI interrupt, as AutoRead's burst does, and the CPU is free while
    // the bytes shift (at 400 kHz about 120 us for the count, 345 us for a
    // 12-byte frame). startFifoCountRead() reads FIFO_COUNTH/L (2 bytes,
    // big-endian as the part sends them) into buffer, startFifoRead() pops
    // length (1..255) bytes from FIFO_R_W. Ok when started (readPending()
    // until it ends), Busy (a transfer of this device's runs, or AutoRead
    // owns the reads), BadArgument (null buffer, length 0), NotReady, or the
    // transport's refusal. The buffer must stay untouched until the end.
    MpuStatus startFifoCountRead(uint8_t buffer[2]);
    MpuStatus startFifoRead(uint8_t *buffer, uint8_t length);
    // The end of the started read: NoData while it runs (each call counts
    // one check toward setPollTimeout()'s bound, then it is aborted:
    // Timeout), Ok once the bytes are in the buffer (reported once), or the
    // bus error it ended with (reported once).
    MpuStatus fifoReadResult();
    // The AutoRead queue's storage (scratchBytes bytes) as a buffer for
    // FIFO reads, so that a FIFO-mode caller needs no buffer of its own:
    // nullptr while the data-ready interrupt runs in AutoRead mode (the
    // interrupt owns the queue then). Any other mode, or none: the queue
    // is unused and its content is not kept.
    static const uint8_t scratchBytes = MPU6050_SAMPLE_QUEUE * 14u;
    uint8_t *scratch();
    // Reads INT_STATUS (clearing it): overflow = FIFO_OFLOW_INT, or an
    // overflow seen earlier by readSampleIfReady(), calibrate() or startPolledRead().
    MpuStatus readFifoOverflow(bool &overflow);
    uint8_t fifoFrameSize() const { return fifoFrame_; }

    // ---- calibration ----
    // At rest: average `samples` new samples (1..65535; 0 is BadArgument),
    // each taken when DATA_RDY_INT is set (readSampleIfReady, waiting at
    // most two sample periods for each: Timeout otherwise). gyroBias =
    // mean; accelOffset = mean - (+-LSB per g on the `up` axis, 0 on the
    // others). int32 sums, means rounded half away from zero. Stored in
    // the device as well (setCalibration) when Ok. Busy if AutoRead is on.
    // up = Auto: the axis whose +-1 g the mean is within
    // MPU6050_LEVEL_TOLERANCE_MG of on every axis (a board flat, on its
    // side or upside down); when none is (a tilted board), accelOffset is 0:
    // the tilt is gravity, and taking it as an offset would turn every
    // later reading by it. calibrationUp() tells which. Moved (out and the
    // stored calibration unchanged) when a gyro reading strayed more than
    // MPU6050_CALIBRATION_STILL_DPS from the first: calibrate again, still (on a
    // platform that vibrates that much, calibrate once at rest and store
    // it: calibration_store.h, or loosen the test). stillDps: the limit,
    // deg/s, 0..255; 0: no stillness test. up = None (or any value that is
    // not an axis or Auto): BadArgument.
    MpuStatus calibrate(uint16_t samples, Mpu6050Calibration &out, MpuAxis up = MpuAxis::ZPlus,
                        uint8_t stillDps = MPU6050_CALIBRATION_STILL_DPS);
    // The up axis the last successful calibrate() took: its argument, or
    // with Auto the axis found (None: none, accelOffset 0). XPlus before any
    // (the device's bytes start at zero).
    MpuAxis calibrationUp() const { return calUp_; }
    void setCalibration(const Mpu6050Calibration &calibration) { calibration_ = calibration; }
    const Mpu6050Calibration &calibration() const { return calibration_; }

    // ---- factory self-test (RM 4.1, PS 6.1, 6.2; self_test.h) ----
    // Keep the part still. Reads the factory trim, runs at 1 kHz with the
    // test's ranges (+-8 g, +-250 deg/s): `samples` (1..65535) averaged with
    // self-test off, on, and off again, 50 samples dropped after each
    // change; then writes the driver's divider, DLPF and ranges back (also
    // after a failed step). About 3 x (50 + samples) ms: 450 ms by default.
    // Ok: out holds the verdict (out.passed(); per axis the trim, the
    // response and its change from the trim in 0.1 %). BadArgument
    // (samples 0), BadWhoAmI (a part begin() accepted as a clone: the trim
    // formulas are the MPU-6050's, a clone's verdict would be false),
    // NotReady, Busy (AutoRead or the FIFO is on: stop them first),
    // Timeout (no sample in 40 polls, 2 ms and more), or a bus error; out is then
    // untouched. lastSample() and the calibration are kept as they were.
    // Include MPU6050Gravity.h (or mpu6050gravity/self_test.h) to use it.
    MpuStatus selfTest(Mpu6050SelfTest &out, uint16_t samples = 100);

    // ---- units, from the last sample read (readSample*, pollSample) ----
    const Mpu6050Raw &lastSample() const { return last_; }
    int16_t accelX_mg() const { return accel_mg(last_.ax, accelRange_); }
    int16_t accelY_mg() const { return accel_mg(last_.ay, accelRange_); }
    int16_t accelZ_mg() const { return accel_mg(last_.az, accelRange_); }
    int32_t gyroX_cdps() const { return gyro_cdps(last_.gx, gyroRange_); }
    int32_t gyroY_cdps() const { return gyro_cdps(last_.gy, gyroRange_); }
    int32_t gyroZ_cdps() const { return gyro_cdps(last_.gz, gyroRange_); }
    int16_t temperature_cdegC() const { return temp_cdegC(last_.temp); }

    // Conversions, exact rational values rounded to nearest, halves away
    // from zero:
    // counts * 1000 / (16384 >> range index) mg: -16000..16000 at +-16 g.
    static int16_t accel_mg(int16_t counts, MpuAccelRange range);
    // counts * 100 / (131, 65.5, 32.8, 16.4) centi-deg/s: up to
    // +-199805 at +-2000 deg/s (hence int32). About 600 cycles (a division).
    static int32_t gyro_cdps(int16_t counts, MpuGyroRange range);
    // (raw / 340 + 36.53) degC in centi-degC = (5 raw + 62101) / 17:
    // -5985..13290 (never a tie: 17 is odd).
    static int16_t temp_cdegC(int16_t raw);

    // Big-endian decode of the 14 bytes at 0x3B..0x48.
    static void decode(const uint8_t *bytes, Mpu6050Raw &out);

private:
    static void burstDone(TwiStatus result, void *context);
    static void pollStatusDone(TwiStatus result, void *context);
    static void healthWhoDone(TwiStatus result, void *context);
    static void healthDone(TwiStatus result, void *context);
    void startBurstNow();
    enum : uint8_t { kReadData = 0, kReadPoll = 1, kReadHealth = 2 };
    static void fifoReadDone(TwiStatus result, void *context);
    MpuStatus startFifoTransfer(uint8_t reg, uint8_t *buffer, uint8_t length);
    MpuStatus startAsyncRead(uint8_t reg, uint8_t *buffer, uint8_t length, TwiCallback done, uint8_t kind);
    MpuStatus fromTwi(TwiStatus st);
    MpuStatus configure(MpuClock clock, uint8_t divider, uint8_t dlpf, MpuGyroRange gyroRange,
                        MpuAccelRange accelRange, bool waitGyro);
    MpuStatus restoreWith(MpuClock clock, uint8_t divider, uint8_t dlpf, MpuGyroRange gyroRange,
                          MpuAccelRange accelRange, bool &wasAsleep);

    uint8_t address_;
    uint8_t acceptIds_;
    uint8_t whoAmI_;
    uint8_t lastRegValue_;
    bool ready_;
    TwiStatus lastTwi_;
    MpuAccelRange accelRange_;
    MpuGyroRange gyroRange_;
    uint8_t dlpf_;
    uint8_t divider_;
    uint8_t pwrMgmt1_;
    MpuClock clock_;                  // the clock source last written (restore(wasAsleep))
    uint8_t fifoFrame_;
    volatile bool fifoOverflowSeen_;  // also set by a poll's completion interrupt
    uint8_t intMask_;                 // EIMSK bit of the INT wire's pin (Mpu6050Config::intPin)
    MpuAxis calUp_;                   // calibrationUp()
    // pollTimeout() XOR its default: 0 in a zeroed device means 2000.
    static const uint16_t kDefaultPollTimeout = 2000;
    uint16_t pollTimeoutX_;
    Mpu6050Calibration calibration_;
    Mpu6050Raw last_;

    // Interrupt path (shared with the ISRs).
    volatile uint8_t intMode_;        // 0: off, 1 + MpuIntMode
    volatile bool readPending_;
    volatile bool fifoReadOk_;        // a started FIFO read ended Ok, not yet reported
    volatile uint8_t queueHead_;      // next slot the interrupt fills
    volatile uint8_t queueCount_;     // samples waiting
    volatile TwiStatus asyncError_;   // Ok: none
    volatile uint16_t drdyCount_;
    volatile uint16_t overrunCount_;
    volatile uint16_t droppedCount_;
    volatile uint16_t completedCount_;
    volatile uint16_t errorCount_;
    uint8_t pollStatus_;              // INT_STATUS, as startPolledRead() read it
    volatile uint8_t readKind_;       // the read in flight: kReadData, kReadPoll, kReadHealth
    volatile bool burstDeferred_;     // a pulse came during the health read: its burst follows it
    volatile uint8_t healthState_;    // startHealthRead(): 0 none, 1 on the bus, 2 ended (healthStatus_)
    volatile TwiStatus healthStatus_;
    uint8_t healthBuf_[2];            // WHO_AM_I, PWR_MGMT_1
    Mpu6050Raw queue_[MPU6050_SAMPLE_QUEUE];
};

// The INT pin's vector: INT0 on the UNO (PD2), INT4 on the Mega (PE4); both
// are Arduino pin 2. On the ATmega32U4 (Leonardo, Micro) pins 2 and 3 are
// the I2C lines, so the INT wire goes to pin 7: INT6 (PE6).
#if defined(__AVR_ATmega2560__) || defined(__AVR_ATmega1280__)
#define MPU6050_INT_vect INT4_vect
#elif defined(__AVR_ATmega32U4__)
#define MPU6050_INT_vect INT6_vect
#else
#define MPU6050_INT_vect INT0_vect
#endif

// Define the data-ready interrupt handler for one device, at file scope
// (the INT wire on MPU6050_INT_PIN).
#define MPU6050_DATA_READY_ISR(device) \
    ISR(MPU6050_INT_vect) { (device).handleDataReady(); }
// The same for the INT wire on pin 3 (Mpu6050Config::intPin = 3): INT1 on
// the UNO and Nano (PD3), INT5 on the Mega (PE5). Not on the ATmega32U4,
// where pin 3 is SCL: the macro stops the build there.
#if defined(__AVR_ATmega2560__) || defined(__AVR_ATmega1280__)
#define MPU6050_INT_PIN3_vect INT5_vect
#elif !defined(__AVR_ATmega32U4__)
#define MPU6050_INT_PIN3_vect INT1_vect
#endif
#ifdef MPU6050_INT_PIN3_vect
#define MPU6050_DATA_READY_ISR_PIN3(device) \
    ISR(MPU6050_INT_PIN3_vect) { (device).handleDataReady(); }
#else
#define MPU6050_DATA_READY_ISR_PIN3(device) \
    static_assert(false, "MPU6050_DATA_READY_ISR_PIN3: pin 3 is SCL on the ATmega32U4 "    \
                         "(Leonardo, Micro); wire INT to pin 7 and use MPU6050_DATA_READY_ISR");
#endif

#endif
