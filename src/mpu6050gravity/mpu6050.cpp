// MPU-6050 driver: see mpu6050.h. RM = Register Map rev 4.2, PS = Product
// Specification rev 3.4.
#include "mpu6050gravity/mpu6050.h"

#include <stddef.h>

#include <avr/io.h>
#include <avr/pgmspace.h>
#include <util/delay.h>

namespace {

// PWR_MGMT_1 (RM 4.28).
const uint8_t kDeviceReset = 0x80;
const uint8_t kSleep = 0x40;
const uint8_t kPwrMgmt1AfterReset = 0x40;   // RM 3: reset value, asleep (also in MPU6050Device())
// SIGNAL_PATH_RESET (RM 4.26): gyro, accel and temperature paths.
const uint8_t kSignalPathResetAll = 0x07;
// USER_CTRL (RM 4.27).
const uint8_t kUserCtrlFifoEn = 0x40;
const uint8_t kUserCtrlFifoReset = 0x04;
// INT_PIN_CFG (RM 4.15): INT_LEVEL 0 (active high), INT_OPEN 0 (push-pull),
// LATCH_INT_EN 0 (50 us pulse), INT_RD_CLEAR 0 (cleared by reading INT_STATUS).
const uint8_t kIntPinCfg = 0x00;
const uint8_t kIntEnableDataReady = 0x01;   // INT_ENABLE.DATA_RDY_EN (RM 4.16)

// DEVICE_RESET needs about 100 ms before the part answers normally (RM 4.28
// note, PS 6.1); the gyro needs about 30 ms to start after wake-up (PS 6.1).
const uint16_t kResetWait_ms = 100;
const uint16_t kGyroStartup_ms = 30;

// Gyro LSB per deg/s times 10, by FS_SEL (RM 4.19): 131, 65.5, 32.8, 16.4.
const uint16_t kGyroLsbX10[4] PROGMEM = {1310u, 655u, 328u, 164u};

const char kNameOk[] PROGMEM = "Ok";
const char kNameNoData[] PROGMEM = "NoData";
const char kNameNoAck[] PROGMEM = "NoAck";
const char kNameBadWhoAmI[] PROGMEM = "BadWhoAmI";
const char kNameResetFailed[] PROGMEM = "ResetFailed";
const char kNameDataNack[] PROGMEM = "DataNack";
const char kNameBusError[] PROGMEM = "BusError";
const char kNameTimeout[] PROGMEM = "Timeout";
const char kNameBusy[] PROGMEM = "Busy";
const char kNameNotReady[] PROGMEM = "NotReady";
const char kNameBadArgument[] PROGMEM = "BadArgument";
const char kNameCalibrationMismatch[] PROGMEM = "CalibrationMismatch";
const char kNameInterruptsOff[] PROGMEM = "InterruptsOff";
const char kNameNoHandler[] PROGMEM = "NoHandler";
const char kNameMoved[] PROGMEM = "Moved";
const char kNameBusTooSlow[] PROGMEM = "BusTooSlow";
const char kNameUnknown[] PROGMEM = "Unknown";
const char *const kNames[] PROGMEM = {
    kNameOk, kNameNoData, kNameNoAck, kNameBadWhoAmI, kNameResetFailed, kNameDataNack,
    kNameBusError, kNameTimeout, kNameBusy, kNameNotReady, kNameBadArgument,
    kNameCalibrationMismatch, kNameInterruptsOff, kNameNoHandler, kNameMoved, kNameBusTooSlow};
static_assert(sizeof kNames / sizeof kNames[0] == static_cast<uint8_t>(MpuStatus::BusTooSlow) + 1u,
              "one name per MpuStatus, in order");

inline uint8_t rangeIndex(uint8_t bits) { return static_cast<uint8_t>((bits >> 3) & 3u); }

// num / den rounded to nearest, halves away from zero; den > 0.
__attribute__((noinline)) int32_t divRound(int32_t num, uint32_t den)
{
    if (num >= 0) {
        return static_cast<int32_t>((static_cast<uint32_t>(num) + den / 2u) / den);
    }
    const uint32_t mag = static_cast<uint32_t>(0) - static_cast<uint32_t>(num);
    return -static_cast<int32_t>((mag + den / 2u) / den);
}

// Out of line: called six times per corrected sample, inlining it costs
// about 400 bytes of flash for a few cycles.
__attribute__((noinline)) int16_t saturate16(int32_t v)
{
    if (v > 32767) return 32767;
    if (v < -32768) return -32768;
    return static_cast<int16_t>(v);
}

// a - b saturated at the int16 limits. The difference wraps exactly when a
// and b differ in sign and the result's sign differs from a's; the limit
// then takes a's side. Written on the bits (avr-gcc 5.4 spends about 35
// cycles on __builtin_sub_overflow for this; six run per sample).
inline __attribute__((always_inline)) int16_t subSat16(int16_t a, int16_t b)
{
    const uint16_t r = (uint16_t)((uint16_t)a - (uint16_t)b);
    if ((int16_t)(((uint16_t)a ^ (uint16_t)b) & ((uint16_t)a ^ r)) < 0) {
        return a < 0 ? INT16_MIN : INT16_MAX;
    }
    return (int16_t)r;
}

// A word read big-endian into a little-endian int16: its two bytes swapped.
inline __attribute__((always_inline)) int16_t swapBytes(int16_t v)
{
    const uint16_t u = static_cast<uint16_t>(v);
    return static_cast<int16_t>(static_cast<uint16_t>((u << 8) | (u >> 8)));
}

bool idAccepted(uint8_t id, uint8_t acceptIds)
{
    if (id == MPU6050_WHO_AM_I_GENUINE) return true;
    if (id == 0x70) return (acceptIds & MPU6050_ACCEPT_ID_0x70) != 0;
    if (id == 0x72) return (acceptIds & MPU6050_ACCEPT_ID_0x72) != 0;
    if (id == 0x98) return (acceptIds & MPU6050_ACCEPT_ID_0x98) != 0;
    return false;
}

// The external interrupt of the INT wire's pin, Arduino pin 2 or 3: INT0
// (PD2) or INT1 (PD3) on the UNO and Nano, sense bits in EICRA (ATmega328P
// 13.2.1); INT4 (PE4) or INT5 (PE5) on the Mega, in EICRB. On the
// ATmega32U4 pins 2 and 3 are the I2C lines (SDA PD1, SCL PD0): the INT wire
// goes to pin 7, INT6 (PE6), sense bits ISC61:60 in EICRB (ATmega32U4
// 11.1.2). A flag bit in EIFR sits where its mask bit sits in EIMSK.

// Everything below works on the pin's EIMSK bit (MPU6050Device::intMask_),
// which begin() picks once: the pin's data-direction bit and its two sense
// bits follow from it. kIntMaskMain is MPU6050_INT_PIN's; kIntMaskPin3 is 0
// where pin 3 has no usable interrupt (begin() refuses intPin 3 there).
#if defined(__AVR_ATmega2560__) || defined(__AVR_ATmega1280__)
const uint8_t kIntMaskMain = _BV(INT4), kIntMaskPin3 = _BV(INT5);
const uint8_t kEdgeMain = 0x03, kEdgePin3 = 0x0C;   // ISC41:40, ISC51:50
#define MPU_INT_DDR DDRE     // PE4, PE5: the same bit as the mask
#define MPU_INT_EICR EICRB
inline uint8_t ddrBit(uint8_t m) { return m; }
#elif defined(__AVR_ATmega32U4__)
const uint8_t kIntMaskMain = _BV(INT6), kIntMaskPin3 = 0;
const uint8_t kEdgeMain = 0x30, kEdgePin3 = 0;      // ISC61:60
#define MPU_INT_DDR DDRE     // PE6: the same bit as the mask
#define MPU_INT_EICR EICRB
inline uint8_t ddrBit(uint8_t m) { return m; }
#else
const uint8_t kIntMaskMain = _BV(INT0), kIntMaskPin3 = _BV(INT1);
const uint8_t kEdgeMain = 0x03, kEdgePin3 = 0x0C;   // ISC01:00, ISC11:10
#define MPU_INT_DDR DDRD     // PD2, PD3: two bits above the mask
#define MPU_INT_EICR EICRA
inline uint8_t ddrBit(uint8_t m) { return static_cast<uint8_t>(m << 2); }
#endif
// The EIMSK bit for Mpu6050Config::intPin: 0 for pin 0 (no INT wire),
// kNoIntPin for a pin that cannot take the INT wire.
const uint8_t kNoIntPin = 0xFF;
inline uint8_t intMaskOf(uint8_t pin)
{
    if (pin == 0) return 0;
    if (pin == MPU6050_INT_PIN) return kIntMaskMain;
    return pin == 3 && kIntMaskPin3 ? kIntMaskPin3 : kNoIntPin;
}
// ISCn1:ISCn0 = 3, rising edge, for the pin's interrupt; none for mask 0
// (INT not wired: every step below is then a no-op).
inline uint8_t risingEdgeBits(uint8_t m)
{
    return m == kIntMaskMain ? kEdgeMain : m ? kEdgePin3 : 0x00;
}

// Put the pin's external interrupt in rising-edge mode without unmasking
// it. The reset default (ISCn1:0 = 0) is the low-level mode, which simavr
// evaluates on every cycle (about 2.7 times slower runs) and which would
// fire continuously on silicon once unmasked with the pin idle low.
void selectRisingEdge(uint8_t m) { MPU_INT_EICR |= risingEdgeBits(m); }

// The pin as an input, rising-edge mode, its flag cleared, still masked:
// done before INT_ENABLE is written, so an edge from the first sample after
// that write stays latched in the flag and is taken when the interrupt is
// unmasked (clearing the flag after the write could lose it silently).
void armAvrInterrupt(uint8_t m)
{
    EIMSK &= static_cast<uint8_t>(~m);
    MPU_INT_DDR &= static_cast<uint8_t>(~ddrBit(m));
    selectRisingEdge(m);
    EIFR = m;
}

void enableAvrInterrupt(uint8_t m, bool on)
{
    if (on) {
        EIMSK |= m;
    } else {
        EIMSK &= static_cast<uint8_t>(~m);
    }
}

}  // namespace

// avr-libc's start-up code makes every vector a program does not define a
// weak alias of __bad_interrupt (which jumps to the reset vector): the
// vector of the INT wire's pin without a handler is that address. Weak
// here too, so the compiler cannot assume the addresses differ.
extern "C" void __bad_interrupt(void) __attribute__((weak));
// (MPU6050_INT_vect and MPU6050_INT_PIN3_vect, mpu6050.h, are avr-libc's
// vector names: __vector_1 and __vector_2, __vector_5 and __vector_6 on
// the Mega, __vector_7 (INT6) on the ATmega32U4.)
extern "C" void MPU6050_INT_vect(void) __attribute__((weak));
#ifdef MPU6050_INT_PIN3_vect
extern "C" void MPU6050_INT_PIN3_vect(void) __attribute__((weak));
#endif

namespace {

// The vector of the pin whose EIMSK bit is m (not 0).
#ifdef MPU6050_INT_PIN3_vect
inline void (*vectorOf(uint8_t m))(void) { return m == kIntMaskPin3 ? &MPU6050_INT_PIN3_vect : &MPU6050_INT_vect; }
#else
inline void (*vectorOf(uint8_t))(void) { return &MPU6050_INT_vect; }
#endif

}  // namespace

const char *mpuStatusName(MpuStatus status)
{
    const uint8_t i = static_cast<uint8_t>(status);
    if (i >= sizeof(kNames) / sizeof(kNames[0])) return kNameUnknown;
    return reinterpret_cast<const char *>(pgm_read_word(&kNames[i]));
}

// TwiStatus -> MpuStatus, indexed by the TwiStatus value. A table in flash:
// a switch here becomes a lookup table that avr-gcc places in RAM.
const uint8_t kFromTwi[] PROGMEM = {
    static_cast<uint8_t>(MpuStatus::Ok),              // Ok
    static_cast<uint8_t>(MpuStatus::BusError),        // Pending: never a final result
    static_cast<uint8_t>(MpuStatus::Busy),            // Busy
    static_cast<uint8_t>(MpuStatus::NoAck),           // AddressNack
    static_cast<uint8_t>(MpuStatus::DataNack),        // DataNack
    static_cast<uint8_t>(MpuStatus::BusError),        // BusError
    static_cast<uint8_t>(MpuStatus::BusError),        // ArbitrationLost
    static_cast<uint8_t>(MpuStatus::Timeout),         // Timeout
    static_cast<uint8_t>(MpuStatus::BadArgument),     // BadArgument
    static_cast<uint8_t>(MpuStatus::NotReady),        // NotStarted
    static_cast<uint8_t>(MpuStatus::InterruptsOff),   // InterruptsOff
    static_cast<uint8_t>(MpuStatus::BusError)};       // UnexpectedState
static_assert(sizeof kFromTwi == static_cast<uint8_t>(TwiStatus::UnexpectedState) + 1u,
              "kFromTwi must list every TwiStatus in order");

MpuStatus MPU6050Device::fromTwi(TwiStatus st)
{
    lastTwi_ = st;
    const uint8_t i = static_cast<uint8_t>(st);
    if (i >= sizeof kFromTwi) return MpuStatus::BusError;
    return static_cast<MpuStatus>(pgm_read_byte(&kFromTwi[i]));
}

MpuStatus MPU6050Device::begin(uint8_t address, uint8_t acceptIds)
{
    Mpu6050Config c;
    c.address = address;
    c.acceptIds = acceptIds;
    return begin(c);
}

MpuStatus MPU6050Device::begin(const Mpu6050Config &config)
{
    ready_ = false;
    whoAmI_ = 0;
    if ((config.address != MPU6050_ADDRESS_AD0_LOW && config.address != MPU6050_ADDRESS_AD0_HIGH) ||
        config.dlpf > 6) {
        return MpuStatus::BadArgument;
    }
    const uint8_t mask = intMaskOf(config.intPin);
    if (mask == kNoIntPin) return MpuStatus::BadArgument;
    if (intMode_ != 0) {
        intMode_ = 0;
        enableAvrInterrupt(intMask_, false);
    }
    intMask_ = mask;
    twiAbort();   // nothing of a previous life may still be on the bus
    selectRisingEdge(intMask_);
    twiBegin(config.busClock, config.internalPullups);
    address_ = config.address;
    acceptIds_ = config.acceptIds;
    fifoFrame_ = 0;
    fifoOverflowSeen_ = false;

    // RM 4.28: DEVICE_RESET restores every register default; the part then
    // sleeps (PWR_MGMT_1 = 0x40).
    MpuStatus st = fromTwi(twiWriteByte(address_, MPU6050_REG_PWR_MGMT_1, kDeviceReset));
    if (st != MpuStatus::Ok) return st;
    _delay_ms(kResetWait_ms);
    uint8_t v = 0;
    st = fromTwi(twiReadByte(address_, MPU6050_REG_PWR_MGMT_1, v));
    if (st != MpuStatus::Ok) return st;
    if (v != kPwrMgmt1AfterReset) {
        lastRegValue_ = v;
        return MpuStatus::ResetFailed;
    }
    st = fromTwi(twiReadByte(address_, MPU6050_REG_WHO_AM_I, v));
    if (st != MpuStatus::Ok) return st;
    whoAmI_ = v;
    if (!idAccepted(v, config.acceptIds)) return MpuStatus::BadWhoAmI;
    pwrMgmt1_ = kPwrMgmt1AfterReset;
    ready_ = true;   // the bus works and the part is ours: setters allowed from here
    return configure(config.clock, config.sampleRateDivider, config.dlpf, config.gyroRange, config.accelRange,
                     true);
}

bool MPU6050Device::acceptsId(uint8_t id) const { return idAccepted(id, acceptIds_); }

MpuStatus MPU6050Device::restore(const Mpu6050Config &config, bool &wasAsleep)
{
    wasAsleep = false;
    if (!ready_) return MpuStatus::NotReady;
    if (config.dlpf > 6) return MpuStatus::BadArgument;
    return restoreWith(config.clock, config.sampleRateDivider, config.dlpf, config.gyroRange, config.accelRange,
                       wasAsleep);
}

MpuStatus MPU6050Device::restore(bool &wasAsleep)
{
    // clock_, not pwrMgmt1_'s clock bits: restoreWith() replaces them with
    // the register's (0 after a reset) before it writes the clock again, so
    // a restore that failed half-way would leave the internal oscillator
    // for the next try.
    wasAsleep = false;
    if (!ready_) return MpuStatus::NotReady;
    return restoreWith(clock_, divider_, dlpf_, gyroRange_, accelRange_, wasAsleep);
}

MpuStatus MPU6050Device::restoreWith(MpuClock clock, uint8_t divider, uint8_t dlpf, MpuGyroRange gyroRange,
                                     MpuAccelRange accelRange, bool &wasAsleep)
{
    if (intMode_ != 0) {
        intMode_ = 0;
        enableAvrInterrupt(intMask_, false);
    }
    twiAbort();   // a burst left running by the fault
    uint8_t v = 0;
    MpuStatus st = fromTwi(twiReadByte(address_, MPU6050_REG_WHO_AM_I, v));
    if (st != MpuStatus::Ok) return st;
    if (!idAccepted(v, acceptIds_)) {
        lastRegValue_ = v;
        return MpuStatus::BadWhoAmI;
    }
    st = fromTwi(twiReadByte(address_, MPU6050_REG_PWR_MGMT_1, v));
    if (st != MpuStatus::Ok) return st;
    // RM 4.28: SLEEP set (0x40 is the reset value) means the part has
    // restarted; the clock is then written while it still sleeps and it is
    // woken last, as in begin().
    wasAsleep = (v & kSleep) != 0;
    pwrMgmt1_ = static_cast<uint8_t>(v & (kSleep | 0x07u));
    return configure(clock, divider, dlpf, gyroRange, accelRange, false);
}

void MPU6050Device::abortRead()
{
    if (readPending_) twiAbort();   // burstDone() records Timeout
}

MpuStatus MPU6050Device::configure(MpuClock clock, uint8_t divider, uint8_t dlpf, MpuGyroRange gyroRange,
                                   MpuAccelRange accelRange, bool waitGyro)
{
    // Clock source while still asleep (RM 4.28: PLL recommended).
    MpuStatus st = setClockSource(clock);
    if (st != MpuStatus::Ok) return st;
    st = writeRegister(MPU6050_REG_SIGNAL_PATH_RESET, kSignalPathResetAll);
    if (st != MpuStatus::Ok) return st;
    st = setSampleRateDivider(divider);
    if (st != MpuStatus::Ok) return st;
    st = setDlpf(dlpf);
    if (st != MpuStatus::Ok) return st;
    st = setGyroRange(gyroRange);
    if (st != MpuStatus::Ok) return st;
    st = setAccelRange(accelRange);
    if (st != MpuStatus::Ok) return st;
    st = writeRegister(MPU6050_REG_INT_PIN_CFG, kIntPinCfg);
    if (st != MpuStatus::Ok) return st;
    st = writeRegister(MPU6050_REG_INT_ENABLE, 0);
    if (st != MpuStatus::Ok) return st;
    // Wake last, so the first sample uses the final configuration.
    st = setSleep(false);
    if (st != MpuStatus::Ok) return st;
    if (waitGyro) _delay_ms(kGyroStartup_ms);
    return MpuStatus::Ok;
}

MpuStatus MPU6050Device::readRegister(uint8_t reg, uint8_t &value)
{
    if (!ready_) return MpuStatus::NotReady;
    return fromTwi(twiReadByte(address_, reg, value));
}

MpuStatus MPU6050Device::writeRegister(uint8_t reg, uint8_t value)
{
    if (!ready_) return MpuStatus::NotReady;
    return fromTwi(twiWriteByte(address_, reg, value));
}

MpuStatus MPU6050Device::readRegisters(uint8_t reg, uint8_t *buffer, uint8_t length)
{
    if (!ready_) return MpuStatus::NotReady;
    return fromTwi(twiRead(address_, reg, buffer, length));
}

MpuStatus MPU6050Device::setAccelRange(MpuAccelRange range)
{
    // ACCEL_CONFIG (RM 4.5): self-test bits 0, AFS_SEL in [4:3].
    const MpuStatus st = writeRegister(MPU6050_REG_ACCEL_CONFIG, static_cast<uint8_t>(range) & 0x18u);
    if (st == MpuStatus::Ok) accelRange_ = range;
    return st;
}

MpuStatus MPU6050Device::setGyroRange(MpuGyroRange range)
{
    // GYRO_CONFIG (RM 4.4): self-test bits 0, FS_SEL in [4:3].
    const MpuStatus st = writeRegister(MPU6050_REG_GYRO_CONFIG, static_cast<uint8_t>(range) & 0x18u);
    if (st == MpuStatus::Ok) gyroRange_ = range;
    return st;
}

MpuStatus MPU6050Device::setDlpf(uint8_t config)
{
    if (!ready_) return MpuStatus::NotReady;
    if (config > 6) return MpuStatus::BadArgument;   // RM 4.3: 7 is reserved
    // CONFIG (RM 4.3): EXT_SYNC_SET 0 (no FSYNC), DLPF_CFG in [2:0].
    const MpuStatus st = writeRegister(MPU6050_REG_CONFIG, config);
    if (st == MpuStatus::Ok) dlpf_ = config;
    return st;
}

MpuStatus MPU6050Device::setSampleRateDivider(uint8_t divider)
{
    const MpuStatus st = writeRegister(MPU6050_REG_SMPLRT_DIV, divider);
    if (st == MpuStatus::Ok) divider_ = divider;
    return st;
}

MpuStatus MPU6050Device::setClockSource(MpuClock clock)
{
    const uint8_t c = static_cast<uint8_t>(clock);
    if (c == 6 || c > 7) return MpuStatus::BadArgument;   // RM 4.28: 6 reserved
    const uint8_t v = static_cast<uint8_t>((pwrMgmt1_ & kSleep) | c);
    const MpuStatus st = writeRegister(MPU6050_REG_PWR_MGMT_1, v);
    if (st == MpuStatus::Ok) {
        pwrMgmt1_ = v;
        clock_ = clock;
    }
    return st;
}

MpuStatus MPU6050Device::setSleep(bool asleep)
{
    const uint8_t v = static_cast<uint8_t>(asleep ? (pwrMgmt1_ | kSleep) : (pwrMgmt1_ & ~kSleep));
    const MpuStatus st = writeRegister(MPU6050_REG_PWR_MGMT_1, v);
    if (st == MpuStatus::Ok) pwrMgmt1_ = v;
    return st;
}

uint32_t MPU6050Device::samplePeriod_us() const
{
    // RM 4.2: sample rate = gyro output rate / (1 + SMPLRT_DIV); the gyro
    // output rate is 8 kHz (125 us) with DLPF_CFG 0 or 7, else 1 kHz.
    const uint32_t base = (dlpf_ == 0 || dlpf_ == 7) ? 125u : 1000u;
    return base * (1u + static_cast<uint32_t>(divider_));
}

uint16_t MPU6050Device::accelLsbPerG() const
{
    return static_cast<uint16_t>(16384u >> rangeIndex(static_cast<uint8_t>(accelRange_)));
}

void MPU6050Device::decode(const uint8_t *b, Mpu6050Raw &out)
{
    // RM 4.17-4.19: every output is big-endian two's complement.
    out.ax = static_cast<int16_t>((static_cast<uint16_t>(b[0]) << 8) | b[1]);
    out.ay = static_cast<int16_t>((static_cast<uint16_t>(b[2]) << 8) | b[3]);
    out.az = static_cast<int16_t>((static_cast<uint16_t>(b[4]) << 8) | b[5]);
    out.temp = static_cast<int16_t>((static_cast<uint16_t>(b[6]) << 8) | b[7]);
    out.gx = static_cast<int16_t>((static_cast<uint16_t>(b[8]) << 8) | b[9]);
    out.gy = static_cast<int16_t>((static_cast<uint16_t>(b[10]) << 8) | b[11]);
    out.gz = static_cast<int16_t>((static_cast<uint16_t>(b[12]) << 8) | b[13]);
}

MpuStatus MPU6050Device::readSample(Mpu6050Raw &out)
{
    if (!ready_) return MpuStatus::NotReady;
    uint8_t b[14];
    const MpuStatus st = fromTwi(twiRead(address_, MPU6050_REG_ACCEL_XOUT_H, b, sizeof b));
    if (st != MpuStatus::Ok) return st;
    decode(b, out);
    last_ = out;
    return MpuStatus::Ok;
}

MpuStatus MPU6050Device::readSampleCorrected(Mpu6050Raw &out)
{
    Mpu6050Raw s;
    MpuStatus st = readSample(s);
    if (st != MpuStatus::Ok) return st;
    st = correct(s);
    if (st != MpuStatus::Ok) return st;
    out = s;
    return MpuStatus::Ok;
}

MpuStatus MPU6050Device::readSampleIfReady(Mpu6050Raw &out)
{
    if (!ready_) return MpuStatus::NotReady;
    uint8_t b[15];
    const MpuStatus st = fromTwi(twiRead(address_, MPU6050_REG_INT_STATUS, b, sizeof b));
    if (st != MpuStatus::Ok) return st;
    if (b[0] & MPU6050_INT_FIFO_OFLOW) fifoOverflowSeen_ = true;
    if (!(b[0] & MPU6050_INT_DATA_RDY)) return MpuStatus::NoData;
    Mpu6050Raw got;
    for (bool again = false;; again = true) {
        decode(b + 1, got);
        if (again || !sameRaw(got, last_)) break;
        // The flag of a sample whose data this read held back (RM 4.17: the
        // user-facing registers copy the internal ones only while the bus
        // is idle): they are in the registers now.
        const MpuStatus st2 = fromTwi(twiRead(address_, MPU6050_REG_ACCEL_XOUT_H, b + 1, 14));
        if (st2 != MpuStatus::Ok) return st2;
    }
    // Struct copies, not copyRaw(): two more calls of that inline function
    // in this file make -Os emit it out of line, and the per-sample
    // pollSample() would pay the call (about 30 cycles a sample, make
    // profile).
    out = got;
    last_ = got;
    return MpuStatus::Ok;
}

MpuStatus MPU6050Device::correct(Mpu6050Raw &s) const
{
    if (calibration_.samples == 0) return MpuStatus::Ok;
    if (calibration_.accelRange != accelRange_ || calibration_.gyroRange != gyroRange_) {
        return MpuStatus::CalibrationMismatch;
    }
    // 16-bit subtractions with the overflow flag (a per-sample path: about
    // 10 cycles each, where widening to 32 bits and a call cost 140).
    s.ax = subSat16(s.ax, calibration_.accelOffset[0]);
    s.ay = subSat16(s.ay, calibration_.accelOffset[1]);
    s.az = subSat16(s.az, calibration_.accelOffset[2]);
    s.gx = subSat16(s.gx, calibration_.gyroBias[0]);
    s.gy = subSat16(s.gy, calibration_.gyroBias[1]);
    s.gz = subSat16(s.gz, calibration_.gyroBias[2]);
    return MpuStatus::Ok;
}

#ifdef __AVR__
// accel[i] = subSat16(raw accel i, offset i), gyro[i] = subSat16(raw gyro i,
// bias i): the six subtractions of correctAxes() in assembly (15 cycles
// each where the compiled form takes about 35: it keeps the operands in
// memory between the overflow tests). Same rule as subSat16: on overflow
// the wrapped difference has the wrong sign, and the limit t (t ^ 0x80),
// t its sign byte, is INT16_MAX or INT16_MIN. raw: Mpu6050Raw (ax, ay, az
// at 0, 2, 4; gx, gy, gz at 8, 10, 12); off: accelOffset[3] then
// gyroBias[3].
extern "C" void fx_sub_sat6(const Mpu6050Raw *raw, const int16_t *off, int16_t *accel, int16_t *gyro)
    __attribute__((naked, used, externally_visible, noinline));
extern "C" void fx_sub_sat6(const Mpu6050Raw *, const int16_t *, int16_t *, int16_t *)
{
    asm volatile(
        "push r28\n\t"
        "push r29\n\t"
        "movw r30, r24\n\t"
        "movw r26, r22\n\t"
        "movw r28, r20\n\t"
        "ldd  r24, Z+0\n\t"
        "ldd  r25, Z+1\n\t"
        "ld   r22, X+\n\t"
        "ld   r23, X+\n\t"
        "sub  r24, r22\n\t"
        "sbc  r25, r23\n\t"
        "brvc 1f\n\t"
        "mov  r24, r25\n\t"
        "lsl  r24\n\t"
        "sbc  r24, r24\n\t"
        "mov  r25, r24\n\t"
        "subi r25, 0x80\n"
        "1:\n\t"
        "std  Y+0, r24\n\t"
        "std  Y+1, r25\n\t"
        "ldd  r24, Z+2\n\t"
        "ldd  r25, Z+3\n\t"
        "ld   r22, X+\n\t"
        "ld   r23, X+\n\t"
        "sub  r24, r22\n\t"
        "sbc  r25, r23\n\t"
        "brvc 2f\n\t"
        "mov  r24, r25\n\t"
        "lsl  r24\n\t"
        "sbc  r24, r24\n\t"
        "mov  r25, r24\n\t"
        "subi r25, 0x80\n"
        "2:\n\t"
        "std  Y+2, r24\n\t"
        "std  Y+3, r25\n\t"
        "ldd  r24, Z+4\n\t"
        "ldd  r25, Z+5\n\t"
        "ld   r22, X+\n\t"
        "ld   r23, X+\n\t"
        "sub  r24, r22\n\t"
        "sbc  r25, r23\n\t"
        "brvc 3f\n\t"
        "mov  r24, r25\n\t"
        "lsl  r24\n\t"
        "sbc  r24, r24\n\t"
        "mov  r25, r24\n\t"
        "subi r25, 0x80\n"
        "3:\n\t"
        "std  Y+4, r24\n\t"
        "std  Y+5, r25\n\t"
        "movw r28, r18\n\t"
        "ldd  r24, Z+8\n\t"
        "ldd  r25, Z+9\n\t"
        "ld   r22, X+\n\t"
        "ld   r23, X+\n\t"
        "sub  r24, r22\n\t"
        "sbc  r25, r23\n\t"
        "brvc 4f\n\t"
        "mov  r24, r25\n\t"
        "lsl  r24\n\t"
        "sbc  r24, r24\n\t"
        "mov  r25, r24\n\t"
        "subi r25, 0x80\n"
        "4:\n\t"
        "std  Y+0, r24\n\t"
        "std  Y+1, r25\n\t"
        "ldd  r24, Z+10\n\t"
        "ldd  r25, Z+11\n\t"
        "ld   r22, X+\n\t"
        "ld   r23, X+\n\t"
        "sub  r24, r22\n\t"
        "sbc  r25, r23\n\t"
        "brvc 5f\n\t"
        "mov  r24, r25\n\t"
        "lsl  r24\n\t"
        "sbc  r24, r24\n\t"
        "mov  r25, r24\n\t"
        "subi r25, 0x80\n"
        "5:\n\t"
        "std  Y+2, r24\n\t"
        "std  Y+3, r25\n\t"
        "ldd  r24, Z+12\n\t"
        "ldd  r25, Z+13\n\t"
        "ld   r22, X+\n\t"
        "ld   r23, X+\n\t"
        "sub  r24, r22\n\t"
        "sbc  r25, r23\n\t"
        "brvc 6f\n\t"
        "mov  r24, r25\n\t"
        "lsl  r24\n\t"
        "sbc  r24, r24\n\t"
        "mov  r25, r24\n\t"
        "subi r25, 0x80\n"
        "6:\n\t"
        "std  Y+4, r24\n\t"
        "std  Y+5, r25\n\t"
        "pop  r29\n\t"
        "pop  r28\n\t"
        "ret\n\t");
}
#endif

MpuStatus MPU6050Device::correctAxes(const Mpu6050Raw &s, int16_t accel[3], int16_t gyro[3]) const
{
    const bool off = calibration_.samples == 0;
    if (off || calibration_.accelRange != accelRange_ || calibration_.gyroRange != gyroRange_) {
        accel[0] = s.ax;
        accel[1] = s.ay;
        accel[2] = s.az;
        gyro[0] = s.gx;
        gyro[1] = s.gy;
        gyro[2] = s.gz;
        return off ? MpuStatus::Ok : MpuStatus::CalibrationMismatch;
    }
#ifdef __AVR__
    static_assert(offsetof(Mpu6050Raw, gx) == 8 && offsetof(Mpu6050Calibration, gyroBias) == 6,
                  "fx_sub_sat6 reads these layouts");
    fx_sub_sat6(&s, calibration_.accelOffset, accel, gyro);
#else
    accel[0] = subSat16(s.ax, calibration_.accelOffset[0]);
    accel[1] = subSat16(s.ay, calibration_.accelOffset[1]);
    accel[2] = subSat16(s.az, calibration_.accelOffset[2]);
    gyro[0] = subSat16(s.gx, calibration_.gyroBias[0]);
    gyro[1] = subSat16(s.gy, calibration_.gyroBias[1]);
    gyro[2] = subSat16(s.gz, calibration_.gyroBias[2]);
#endif
    return MpuStatus::Ok;
}

// ---- data-ready interrupt ------------------------------------------------

MpuStatus MPU6050Device::enableDataReadyInterrupt(MpuIntMode mode)
{
    if (!ready_) return MpuStatus::NotReady;
    // An edge on a pin whose vector has no handler would reset the board,
    // again and again: refuse instead (MPU6050_DATA_READY_ISR or
    // MPU6050_DATA_READY_ISR_PIN3 defines it; attachInterrupt() does too).
    if (intMask_ && vectorOf(intMask_) == &__bad_interrupt) return MpuStatus::NoHandler;
    MpuStatus st = writeRegister(MPU6050_REG_INT_PIN_CFG, kIntPinCfg);
    if (st != MpuStatus::Ok) return st;
    armAvrInterrupt(intMask_);
    st = writeRegister(MPU6050_REG_INT_ENABLE, kIntEnableDataReady);
    if (st != MpuStatus::Ok) return st;
    const uint8_t sreg = SREG;
    cli();
    drdyCount_ = 0;
    overrunCount_ = 0;
    droppedCount_ = 0;
    completedCount_ = 0;
    errorCount_ = 0;
    readPending_ = false;
    readKind_ = kReadData;
    burstDeferred_ = false;
    healthState_ = 0;
    queueHead_ = 0;
    queueCount_ = 0;
    asyncError_ = TwiStatus::Ok;
    intMode_ = static_cast<uint8_t>(1u + static_cast<uint8_t>(mode));
    enableAvrInterrupt(intMask_, true);
    SREG = sreg;
    return MpuStatus::Ok;
}

MpuStatus MPU6050Device::disableDataReadyInterrupt()
{
    if (!ready_) return MpuStatus::NotReady;
    const uint8_t sreg = SREG;
    cli();
    enableAvrInterrupt(intMask_, false);
    intMode_ = 0;
    SREG = sreg;
    // Let a burst still in flight end before the register write.
    return writeRegister(MPU6050_REG_INT_ENABLE, 0);
}

void MPU6050Device::handleDataReady()
{
    drdyCount_ = static_cast<uint16_t>(drdyCount_ + 1u);
    if (intMode_ != 1u + static_cast<uint8_t>(MpuIntMode::AutoRead)) return;
    if (readPending_) {
        // A poll's INT_STATUS read in flight: that poll (DATA_RDY_INT set)
        // or the next one reads this sample. The health check's reads: the
        // burst follows them (healthDone). Anything else: not read.
        // One burst is deferred at most: a second pulse during the same
        // health read (one that hangs until its time-out) is an overrun.
        const uint8_t kind = readKind_;
        if (kind == kReadHealth && !burstDeferred_) burstDeferred_ = true;
        else if (kind != kReadPoll) overrunCount_ = static_cast<uint16_t>(overrunCount_ + 1u);
        return;
    }
    // The burst lands straight in the next queue slot (no staging buffer,
    // no copy). With the queue full that slot holds the oldest sample: it
    // is dropped now, counted, and so never read half overwritten.
    if (queueCount_ == MPU6050_SAMPLE_QUEUE) {
        queueCount_ = static_cast<uint8_t>(queueCount_ - 1u);
        droppedCount_ = static_cast<uint16_t>(droppedCount_ + 1u);
    }
    static_assert(sizeof(Mpu6050Raw) == 14, "a queue slot must be the 14 bytes of ACCEL_XOUT_H..GYRO_ZOUT_L");
    uint8_t *slot = reinterpret_cast<uint8_t *>(&queue_[queueHead_]);
    const TwiStatus st = twiStartRead(address_, MPU6050_REG_ACCEL_XOUT_H, slot, sizeof(Mpu6050Raw),
                                      &MPU6050Device::burstDone, this);
    if (st == TwiStatus::Ok) {
        readPending_ = true;
    } else {
        // Busy: a blocking call of the main loop holds the bus. The sample
        // is not read: counted, not lost silently.
        overrunCount_ = static_cast<uint16_t>(overrunCount_ + 1u);
    }
}

MpuStatus MPU6050Device::startPolledRead()
{
    if (!ready_) return MpuStatus::NotReady;
    if (intMode_ != 1u + static_cast<uint8_t>(MpuIntMode::AutoRead)) return MpuStatus::BadArgument;
    return startAsyncRead(MPU6050_REG_INT_STATUS, &pollStatus_, 1, &MPU6050Device::pollStatusDone, kReadPoll);
}

MpuStatus MPU6050Device::startHealthRead()
{
    if (!ready_) return MpuStatus::NotReady;
    // The state set with interrupts still off: a read that fails at once
    // (its address NACKed) must not have its end overwritten by this.
    const uint8_t sreg = SREG;
    cli();
    const MpuStatus st =
        startAsyncRead(MPU6050_REG_WHO_AM_I, &healthBuf_[0], 1, &MPU6050Device::healthWhoDone, kReadHealth);
    if (st == MpuStatus::Ok) healthState_ = 1;
    SREG = sreg;
    return st;
}

// WHO_AM_I read (in the TWI interrupt): PWR_MGMT_1 next, the read still
// pending meanwhile; a failure ends the check.
void MPU6050Device::healthWhoDone(TwiStatus result, void *context)
{
    MPU6050Device *d = static_cast<MPU6050Device *>(context);
    if (result == TwiStatus::Ok)
        result = twiStartRead(d->address_, MPU6050_REG_PWR_MGMT_1, &d->healthBuf_[1], 1,
                              &MPU6050Device::healthDone, d);
    if (result != TwiStatus::Ok) healthDone(result, context);
}

void MPU6050Device::healthDone(TwiStatus result, void *context)
{
    MPU6050Device *d = static_cast<MPU6050Device *>(context);
    d->readPending_ = false;
    d->readKind_ = kReadData;
    d->healthStatus_ = result;
    d->healthState_ = 2;
    if (d->burstDeferred_) {
        // The pulse that came meanwhile.
        d->burstDeferred_ = false;
        d->startBurstNow();
    }
}

MpuStatus MPU6050Device::healthReadResult(uint8_t &whoAmI, uint8_t &pwrMgmt1)
{
    if (readPending_ && readKind_ == kReadHealth) twiCheckTimeout(pollTimeout());   // may end it with Timeout
    const uint8_t sreg = SREG;
    cli();
    const uint8_t state = healthState_;
    const TwiStatus st = healthStatus_;
    if (state == 2) healthState_ = 0;
    SREG = sreg;
    if (state == 0) return MpuStatus::NoData;
    if (state == 1) return MpuStatus::Busy;
    if (st != TwiStatus::Ok) return fromTwi(st);
    whoAmI = healthBuf_[0];
    pwrMgmt1 = healthBuf_[1];
    return MpuStatus::Ok;
}

// One read on the interrupt-driven TWI, unless one is in flight (Busy).
// Interrupts off from the test to readPending_ = true: the completion, or a
// data-ready pulse that would start a burst, must not come in between.
MpuStatus MPU6050Device::startAsyncRead(uint8_t reg, uint8_t *buffer, uint8_t length, TwiCallback done,
                                        uint8_t kind)
{
    const uint8_t sreg = SREG;
    cli();
    TwiStatus st = TwiStatus::Busy;
    if (!readPending_) {
        st = twiStartRead(address_, reg, buffer, length, done, this);
        if (st == TwiStatus::Ok) {
            readPending_ = true;
            readKind_ = kind;
        }
    }
    SREG = sreg;
    return fromTwi(st);
}

void MPU6050Device::pollStatusDone(TwiStatus result, void *context)
{
    MPU6050Device *d = static_cast<MPU6050Device *>(context);
    d->readPending_ = false;
    d->readKind_ = kReadData;
    if (result != TwiStatus::Ok) {
        d->asyncError_ = result;
        d->errorCount_ = static_cast<uint16_t>(d->errorCount_ + 1u);
        return;
    }
    const uint8_t s = d->pollStatus_;
    if (s & MPU6050_INT_FIFO_OFLOW) d->fifoOverflowSeen_ = true;
    if (s & MPU6050_INT_DATA_RDY) {
        d->startBurstNow();
    }
}

// The burst a pulse would start (the read before it is over, so it starts),
// without counting a pulse: handleDataReady() less its count, one copy of
// that code for the poll and the deferred pulse.
void MPU6050Device::startBurstNow()
{
    drdyCount_ = static_cast<uint16_t>(drdyCount_ - 1u);
    handleDataReady();
}

void MPU6050Device::burstDone(TwiStatus result, void *context)
{
    MPU6050Device *d = static_cast<MPU6050Device *>(context);
    d->readPending_ = false;
    if (result == TwiStatus::Ok) {
        const uint8_t head = d->queueHead_;
        // RM 4.17-4.19: big-endian words in register order, the order of
        // Mpu6050Raw's fields: swap each word's bytes in place.
        Mpu6050Raw &q = d->queue_[head];
        q.ax = swapBytes(q.ax);
        q.ay = swapBytes(q.ay);
        q.az = swapBytes(q.az);
        q.temp = swapBytes(q.temp);
        q.gx = swapBytes(q.gx);
        q.gy = swapBytes(q.gy);
        q.gz = swapBytes(q.gz);
        d->queueHead_ = static_cast<uint8_t>((head + 1u) & (MPU6050_SAMPLE_QUEUE - 1u));
        d->queueCount_ = static_cast<uint8_t>(d->queueCount_ + 1u);   // room made at the start
        d->completedCount_ = static_cast<uint16_t>(d->completedCount_ + 1u);
    } else {
        d->asyncError_ = result;
        d->errorCount_ = static_cast<uint16_t>(d->errorCount_ + 1u);
    }
}

MpuStatus MPU6050Device::pollSample(Mpu6050Raw &out)
{
    if (!ready_) return MpuStatus::NotReady;
    if (readPending_) twiCheckTimeout(pollTimeout());   // may end it with Timeout
    const uint8_t sreg = SREG;
    cli();
    const TwiStatus err = asyncError_;
    if (err != TwiStatus::Ok) {
        asyncError_ = TwiStatus::Ok;
        SREG = sreg;
        return fromTwi(err);
    }
    const uint8_t n = queueCount_;
    if (n == 0) {
        SREG = sreg;
        return MpuStatus::NoData;
    }
    // Straight from the queue slot into out, with interrupts still off
    // (about 60 cycles: the handler must not refill the slot meanwhile),
    // and field by field: a struct assignment is a byte loop here, and
    // this runs once per sample.
    const Mpu6050Raw *q = &queue_[static_cast<uint8_t>((queueHead_ - n) & (MPU6050_SAMPLE_QUEUE - 1u))];
#ifdef __AVR__
    // The slot's own address in a pointer register: its fields are then at
    // displacements 0..13 (LDD reaches 63), not this + 60..73, which made
    // the compiler rebuild the address for every word.
    asm("" : "+b"(q));
#endif
    copyRaw(out, *q);
    queueCount_ = static_cast<uint8_t>(n - 1u);
    SREG = sreg;
    copyRaw(last_, out);
    return MpuStatus::Ok;
}

namespace {
uint16_t readCounter(const volatile uint16_t &c)
{
    const uint8_t sreg = SREG;
    cli();
    const uint16_t v = c;
    SREG = sreg;
    return v;
}
}  // namespace

uint16_t MPU6050Device::dataReadyCount() const { return readCounter(drdyCount_); }
uint16_t MPU6050Device::overrunCount() const { return readCounter(overrunCount_); }
uint16_t MPU6050Device::droppedCount() const { return readCounter(droppedCount_); }
uint16_t MPU6050Device::completedCount() const { return readCounter(completedCount_); }
uint16_t MPU6050Device::errorCount() const { return readCounter(errorCount_); }

// ---- FIFO ------------------------------------------------------------------

MpuStatus MPU6050Device::fifoBegin(uint8_t sources)
{
    if (!ready_) return MpuStatus::NotReady;
    // Slave FIFOs (bits 2..0) are not supported: an external sensor bus is
    // not driven by this driver.
    if (sources & 0x07u) return MpuStatus::BadArgument;
    MpuStatus st = writeRegister(MPU6050_REG_USER_CTRL, 0);
    if (st != MpuStatus::Ok) return st;
    st = writeRegister(MPU6050_REG_FIFO_EN, sources);
    if (st != MpuStatus::Ok) return st;
    uint8_t frame = 0;
    if (sources & MPU6050_FIFO_ACCEL) frame = static_cast<uint8_t>(frame + 6u);
    if (sources & MPU6050_FIFO_TEMP) frame = static_cast<uint8_t>(frame + 2u);
    if (sources & MPU6050_FIFO_GYRO_X) frame = static_cast<uint8_t>(frame + 2u);
    if (sources & MPU6050_FIFO_GYRO_Y) frame = static_cast<uint8_t>(frame + 2u);
    if (sources & MPU6050_FIFO_GYRO_Z) frame = static_cast<uint8_t>(frame + 2u);
    fifoFrame_ = frame;
    // A stale overflow flag belongs to the old contents.
    uint8_t status = 0;
    st = readRegister(MPU6050_REG_INT_STATUS, status);
    if (st != MpuStatus::Ok) return st;
    fifoOverflowSeen_ = false;
    st = writeRegister(MPU6050_REG_USER_CTRL, kUserCtrlFifoReset);
    if (st != MpuStatus::Ok) return st;
    return writeRegister(MPU6050_REG_USER_CTRL, kUserCtrlFifoEn);
}

MpuStatus MPU6050Device::fifoStop()
{
    MpuStatus st = writeRegister(MPU6050_REG_USER_CTRL, 0);
    if (st != MpuStatus::Ok) return st;
    st = writeRegister(MPU6050_REG_FIFO_EN, 0);
    if (st == MpuStatus::Ok) fifoFrame_ = 0;
    return st;
}

MpuStatus MPU6050Device::fifoReset()
{
    // RM 4.27: FIFO_RESET clears the FIFO (and clears itself); FIFO_EN kept.
    return writeRegister(MPU6050_REG_USER_CTRL,
                         static_cast<uint8_t>((fifoFrame_ ? kUserCtrlFifoEn : 0u) | kUserCtrlFifoReset));
}

MpuStatus MPU6050Device::readFifoCount(uint16_t &bytes)
{
    uint8_t b[2];
    const MpuStatus st = readRegisters(MPU6050_REG_FIFO_COUNTH, b, 2);
    if (st == MpuStatus::Ok) bytes = static_cast<uint16_t>((static_cast<uint16_t>(b[0]) << 8) | b[1]);
    return st;
}

MpuStatus MPU6050Device::readFifo(uint8_t *buffer, uint8_t length)
{
    if (buffer == nullptr || length == 0) return MpuStatus::BadArgument;
    // RM 4.32: FIFO_R_W does not auto-increment; a burst pops length bytes.
    return readRegisters(MPU6050_REG_FIFO_R_W, buffer, length);
}

MpuStatus MPU6050Device::startFifoCountRead(uint8_t buffer[2])
{
    return startFifoTransfer(MPU6050_REG_FIFO_COUNTH, buffer, 2);
}

MpuStatus MPU6050Device::startFifoRead(uint8_t *buffer, uint8_t length)
{
    // RM 4.32: FIFO_R_W does not auto-increment; a burst pops length bytes.
    return startFifoTransfer(MPU6050_REG_FIFO_R_W, buffer, length);
}

MpuStatus MPU6050Device::startFifoTransfer(uint8_t reg, uint8_t *buffer, uint8_t length)
{
    if (!ready_) return MpuStatus::NotReady;
    if (buffer == nullptr || length == 0) return MpuStatus::BadArgument;
    // In AutoRead mode the data-ready interrupt starts its own bursts.
    if (intMode_ == 1u + static_cast<uint8_t>(MpuIntMode::AutoRead)) return MpuStatus::Busy;
    // Cleared before the start: a read still in flight (Busy below) has
    // not set it yet, and one that ended was reported.
    fifoReadOk_ = false;
    return startAsyncRead(reg, buffer, length, &MPU6050Device::fifoReadDone, kReadData);
}

void MPU6050Device::fifoReadDone(TwiStatus result, void *context)
{
    MPU6050Device *d = static_cast<MPU6050Device *>(context);
    d->readPending_ = false;
    if (result == TwiStatus::Ok) {
        d->fifoReadOk_ = true;
    } else {
        d->asyncError_ = result;
        d->errorCount_ = static_cast<uint16_t>(d->errorCount_ + 1u);
    }
}

MpuStatus MPU6050Device::fifoReadResult()
{
    if (readPending_) {
        twiCheckTimeout(pollTimeout());   // may end it with Timeout (the callback runs)
        if (readPending_) return MpuStatus::NoData;
    }
    const uint8_t sreg = SREG;
    cli();
    const TwiStatus err = asyncError_;
    asyncError_ = TwiStatus::Ok;
    const bool ok = fifoReadOk_;
    fifoReadOk_ = false;
    SREG = sreg;
    if (err != TwiStatus::Ok) return fromTwi(err);
    return ok ? MpuStatus::Ok : MpuStatus::NoData;
}

uint8_t *MPU6050Device::scratch()
{
    static_assert(sizeof queue_ == scratchBytes, "scratchBytes must be the queue's size");
    if (intMode_ == 1u + static_cast<uint8_t>(MpuIntMode::AutoRead)) return nullptr;
    return reinterpret_cast<uint8_t *>(queue_);
}

MpuStatus MPU6050Device::readFifoOverflow(bool &overflow)
{
    uint8_t status = 0;
    const MpuStatus st = readRegister(MPU6050_REG_INT_STATUS, status);
    if (st != MpuStatus::Ok) return st;
    overflow = fifoOverflowSeen_ || (status & MPU6050_INT_FIFO_OFLOW) != 0;
    fifoOverflowSeen_ = false;
    return MpuStatus::Ok;
}

// ---- calibration -------------------------------------------------------

namespace {

// calibrate(Auto): the axis the mean reading (counts, g counts per g)
// points along: within MPU6050_LEVEL_TOLERANCE_MG of 1 g on it and of 0 on
// the two others; None otherwise. 125 mg is g / 8: a shift.
static_assert(MPU6050_LEVEL_TOLERANCE_MG == 125, "upAxisOf() takes the tolerance as g / 8");
static_assert(static_cast<uint8_t>(MpuAxis::XPlus) == 0 && static_cast<uint8_t>(MpuAxis::XMinus) == 1 &&
                  static_cast<uint8_t>(MpuAxis::YPlus) == 2 && static_cast<uint8_t>(MpuAxis::YMinus) == 3 &&
                  static_cast<uint8_t>(MpuAxis::ZPlus) == 4 && static_cast<uint8_t>(MpuAxis::ZMinus) == 5 &&
                  static_cast<uint8_t>(MpuAxis::Auto) == 6,
              "MpuAxis must be (axis index << 1) | sign, then Auto");
MpuAxis upAxisOf(const int16_t mean[3], uint16_t g)
{
    const uint16_t tol = g >> 3;
    MpuAxis up = MpuAxis::None;
    for (uint8_t i = 0; i < 3; ++i) {
        const int16_t v = mean[i];
        const bool neg = v < 0;
        const uint16_t m = neg ? static_cast<uint16_t>(0u - static_cast<uint16_t>(v)) : static_cast<uint16_t>(v);
        if (m <= tol) continue;                                    // about 0
        if (m + tol < g || m > g + tol || up != MpuAxis::None) return MpuAxis::None;
        up = static_cast<MpuAxis>(2u * i + neg);                   // about 1 g, the only one
    }
    return up;
}

}  // namespace

MpuStatus MPU6050Device::calibrate(uint16_t samples, Mpu6050Calibration &out, MpuAxis up, uint8_t stillDps)
{
    if (!ready_) return MpuStatus::NotReady;
    // Auto, or an axis: anything else (None, a value cast from a number) is
    // refused before it can index accelOffset below.
    if (samples == 0 || static_cast<uint8_t>(up) > static_cast<uint8_t>(MpuAxis::Auto)) return MpuStatus::BadArgument;
    if (intMode_ == 1u + static_cast<uint8_t>(MpuIntMode::AutoRead)) return MpuStatus::Busy;
    int32_t sum[6] = {0, 0, 0, 0, 0, 0};
    int16_t first[3] = {0, 0, 0};   // the first sample's gyro readings: the stillness test
    uint16_t maxDev = 0;            // ... and the largest departure from them
    // Each wait for a new sample is bounded by two sample periods, polled
    // every 50 us (plus the poll's own bus time).
    const uint32_t maxPolls = samplePeriod_us() / 25u + 2u;
    // Drop a sample that may predate the call (DATA_RDY may be stale).
    Mpu6050Raw s;
    MpuStatus st = readSampleIfReady(s);
    if (st != MpuStatus::Ok && st != MpuStatus::NoData) return st;
    for (uint16_t n = 0; n < samples; ++n) {
        st = MpuStatus::NoData;
        for (uint32_t polls = 0; polls <= maxPolls; ++polls) {
            st = readSampleIfReady(s);
            if (st != MpuStatus::NoData) break;
            _delay_us(50);
        }
        if (st == MpuStatus::NoData) return MpuStatus::Timeout;
        if (st != MpuStatus::Ok) return st;
        const int16_t v[6] = {s.ax, s.ay, s.az, s.gx, s.gy, s.gz};
        for (uint8_t i = 0; i < 6; ++i) sum[i] += v[i];
        for (uint8_t i = 0; i < 3; ++i) {
            if (n == 0) first[i] = v[3 + i];
            // |v - first| exactly, in unsigned 16-bit arithmetic (up to 65535).
            const uint16_t uv = static_cast<uint16_t>(v[3 + i]), uf = static_cast<uint16_t>(first[i]);
            const uint16_t m = v[3 + i] >= first[i] ? static_cast<uint16_t>(uv - uf) : static_cast<uint16_t>(uf - uv);
            if (m > maxDev) maxDev = m;
        }
    }
    // Turned meanwhile: the mean rate is not a bias (see
    // MPU6050_CALIBRATION_STILL_DPS). stillDps x 131 counts at +-250
    // deg/s (131 LSB per deg/s, PS 6.1: at most 33405), halved for each
    // wider range; 0: no test.
    const uint16_t maxDevAllowed =
        static_cast<uint16_t>((static_cast<uint16_t>(stillDps) * 131u) >> rangeIndex(static_cast<uint8_t>(gyroRange_)));
    if (stillDps != 0 && maxDev > maxDevAllowed) return MpuStatus::Moved;
    // The means first (accelOffset holds them until gravity is taken off).
    Mpu6050Calibration c;
    for (uint8_t i = 0; i < 3; ++i) {
        c.accelOffset[i] = saturate16(divRound(sum[i], samples));
        c.gyroBias[i] = saturate16(divRound(sum[3 + i], samples));
    }
    const int16_t g = static_cast<int16_t>(accelLsbPerG());
    if (up == MpuAxis::Auto) up = upAxisOf(c.accelOffset, static_cast<uint16_t>(g));
    if (up == MpuAxis::None) {
        memset(c.accelOffset, 0, sizeof c.accelOffset);   // tilted: no offset at all
    } else {
        // MpuAxis is (axis index << 1) | sign (the static_asserts at upAxisOf).
        int16_t &a = c.accelOffset[static_cast<uint8_t>(up) >> 1];
        a = saturate16(static_cast<int32_t>(a) - ((static_cast<uint8_t>(up) & 1u) ? -g : g));
    }
    calUp_ = up;
    c.accelRange = accelRange_;
    c.gyroRange = gyroRange_;
    c.samples = samples;
    calibration_ = c;
    out = c;
    return MpuStatus::Ok;
}

// ---- conversions -----------------------------------------------------------

int16_t MPU6050Device::accel_mg(int16_t counts, MpuAccelRange range)
{
    // mg = counts * 1000 / (16384 >> n) = counts * 125 * 2^n / 2048 (RM 4.17).
    // |counts * 125 * 8| <= 32,768,000: fits int32. Result within +-16000.
    const uint8_t n = rangeIndex(static_cast<uint8_t>(range));
    const int32_t num = static_cast<int32_t>(counts) * 125 * (static_cast<int32_t>(1) << n);
    if (num >= 0) return static_cast<int16_t>((num + 1024) >> 11);
    return static_cast<int16_t>(-((-num + 1024) >> 11));
}

int32_t MPU6050Device::gyro_cdps(int16_t counts, MpuGyroRange range)
{
    // centi-deg/s = counts * 100 / LSB = counts * 1000 / (10 LSB) (RM 4.19).
    const uint16_t den = pgm_read_word(&kGyroLsbX10[rangeIndex(static_cast<uint8_t>(range))]);
    return divRound(static_cast<int32_t>(counts) * 1000, den);
}

int16_t MPU6050Device::temp_cdegC(int16_t raw)
{
    // RM 4.18: T = raw / 340 + 36.53 degC; in centi-degC
    // raw * 100 / 340 + 3653 = (5 raw + 3653 * 17) / 17.
    return static_cast<int16_t>(divRound(static_cast<int32_t>(raw) * 5 + 62101, 17u));
}
