// Interrupt-driven TWI (I2C) master for the ATmega328P (and the ATmega2560,
// ATmega32U4).
//
// One register transaction at a time, run by the TWI interrupt (TWI_vect):
//   write: START, SLA+W, reg, data[0..n-1], STOP
//   read:  START, SLA+W, reg, repeated START, SLA+R, data[0..n-1], STOP
// Start one with twiStartWrite()/twiStartRead(), then either poll
// twiResult() (with twiCheckTimeout() to bound it) or take the completion
// callback. twiWrite()/twiRead() are blocking wrappers for set-up code.
//
// Every transaction ends with exactly one TwiStatus (Ok or an error); the
// hardware status byte (TWSR & 0xF8) seen at the last error is kept for
// diagnosis (twiLastHardwareStatus()). On a time-out, a bus error or an
// unexpected status the TWI unit is reset (TWCR = 0, then re-enabled), so the
// next transaction can start.
//
// Status codes: ATmega328P datasheet, section 22.7, Tables 22-2 (master
// transmitter) and 22-3 (master receiver). Only register names are used, so
// the same code builds for the ATmega2560 (Arduino Mega: SDA pin 20, SCL 21)
// and the ATmega32U4 (Leonardo, Micro: SDA pin 2, SCL 3), whose TWI is the
// same unit (UNO: SDA A4/PC4, SCL A5/PC5).
//
// Resources taken: the TWI unit and its interrupt vector TWI_vect (so it
// cannot share a sketch with Arduino's Wire library, which defines the same
// vector: the link fails with "multiple definition of __vector_24", 39 on the
// Mega, 36 on the ATmega32U4). No timer.
// RAM: 18 bytes of state.
#ifndef MPU6050GRAVITY_TWI_MASTER_H
#define MPU6050GRAVITY_TWI_MASTER_H

#include <stdint.h>

// Result of a transaction or of an attempt to start one.
enum class TwiStatus : uint8_t {
    Ok = 0,           // transaction complete, every byte acknowledged
    Pending,          // started and still running (twiResult() only)
    Busy,             // another transaction is running; nothing was started
    AddressNack,      // SLA+W or SLA+R not acknowledged: no device at the address
    DataNack,         // the device refused a register or data byte
    BusError,         // TWSR 0x00: illegal START/STOP on the bus (hardware reset done)
    ArbitrationLost,  // TWSR 0x38: another master took the bus
    Timeout,          // not finished within the bound (hardware reset done)
    BadArgument,      // null buffer with a non-zero length, or a read of 0 bytes
    NotStarted,       // twiBegin() was not called
    InterruptsOff,    // blocking call with global interrupts disabled: it could never finish
    UnexpectedState   // TWSR held a code the state machine does not expect (see twiLastHardwareStatus())
};

// SCL frequency. SCL = F_CPU / (16 + 2 * TWBR * 4^TWPS) (datasheet 22.5.2),
// TWPS = 0: TWBR = 72 gives 100 kHz and TWBR = 12 gives 400 kHz at 16 MHz.
enum class TwiClock : uint8_t {
    Standard100kHz = 0,
    Fast400kHz = 1
};

// Completion callback. Called exactly once per started transaction, with its
// final status: from the TWI interrupt when the bus ends it, or from inside
// twiCheckTimeout()/twiAbort() when the owner ends it. In the interrupt case
// interrupts are disabled while it runs: keep it short (set a flag, copy a
// few bytes, or start the next transaction, which is allowed).
typedef void (*TwiCallback)(TwiStatus result, void *context);

// Enable the TWI unit at the given clock. internalPullups = true turns on
// the AVR's internal pull-ups on SDA/SCL (20..50 kOhm: weak; most MPU-6050
// breakouts already have 2.2..10 kOhm on board, so the default is off).
// May be called again to change the clock while idle; a running transaction
// is aborted (its callback gets Timeout).
void twiBegin(TwiClock clock = TwiClock::Fast400kHz, bool internalPullups = false);

// Abort any transaction (callback gets Timeout), disable the TWI unit and
// release SDA/SCL.
void twiEnd();

// Start a register write: SLA+W (address = 7-bit address, 0..127), reg, then
// length bytes from data (length 0..255; data may be null when length is 0).
// The data buffer must stay valid until the transaction ends.
// Returns Ok (started), Busy, BadArgument or NotStarted.
TwiStatus twiStartWrite(uint8_t address, uint8_t reg, const uint8_t *data, uint8_t length,
                        TwiCallback done = nullptr, void *context = nullptr);

// Start a register read: SLA+W, reg, repeated START, SLA+R, then length bytes
// (1..255) into buffer, the last one NACKed as the I2C protocol requires.
// The buffer must stay valid (and unread) until the transaction ends.
// Returns Ok (started), Busy, BadArgument or NotStarted.
TwiStatus twiStartRead(uint8_t address, uint8_t reg, uint8_t *buffer, uint8_t length,
                       TwiCallback done = nullptr, void *context = nullptr);

// Pending while a transaction runs; afterwards the final status of the last
// transaction (Ok before the first one).
TwiStatus twiResult();

// true while a transaction runs (twiResult() == Pending).
bool twiBusy();

// Bound for the non-blocking path. Call it regularly while a transaction is
// pending (from the main loop, or from a periodic tick of your own): each
// call counts one "check" since the transaction started; when a call finds
// the transaction still pending after maxChecks earlier checks, it aborts it
// (STOP, TWI reset) and the transaction ends with Timeout. The owner chooses
// what a check is worth (a main-loop pass, a millisecond...). Returns
// twiResult() after the check. When idle it does nothing and returns the
// last result.
TwiStatus twiCheckTimeout(uint16_t maxChecks);

// End the running transaction now with Timeout (STOP, TWI reset, callback).
// Returns Timeout when a transaction was aborted, else the last result.
TwiStatus twiAbort();

// TWSR & 0xF8 as seen by the state machine at the last error (AddressNack:
// 0x20/0x48, DataNack: 0x30, BusError: 0x00, ArbitrationLost: 0x38,
// UnexpectedState: the unexpected code); 0xF8 when no error happened yet.
uint8_t twiLastHardwareStatus();

// Blocking register write/read: start, then wait for the end with a bounded
// busy-wait of twiTimeoutBound_us(length) microseconds (polls of 4 us counted
// in CPU cycles from F_CPU, not a timer; time spent in interrupt handlers
// comes on top: a 14-byte read at 400 kHz whose interrupt never comes
// returns Timeout after 1390 us for its 1310 us bound, measured in the
// simulator), waiting first (within the same bound) for a running
// transaction to end. Needs global interrupts enabled
// (returns InterruptsOff without touching the bus otherwise). Returns Ok or
// the transaction's error (AddressNack, DataNack, BusError, ArbitrationLost,
// Timeout, UnexpectedState), Busy when another transaction did not end
// within the bound, BadArgument or NotStarted.
TwiStatus twiWrite(uint8_t address, uint8_t reg, const uint8_t *data, uint8_t length);
TwiStatus twiRead(uint8_t address, uint8_t reg, uint8_t *buffer, uint8_t length);
TwiStatus twiWriteByte(uint8_t address, uint8_t reg, uint8_t value);
TwiStatus twiReadByte(uint8_t address, uint8_t reg, uint8_t &value);

// Time-out bound of the blocking wrappers for a transaction of `length` data
// bytes, in microseconds: TWI_TIMEOUT_BASE_US + (length + 4) bytes of 9 SCL
// periods each at the configured clock (100 kHz before twiBegin()),
// doubled (2 * 90 us per byte at 100 kHz, 2 * 22.5 us at 400 kHz). A
// 14-byte read at 400 kHz: 500 + 18 * 45 = 1310 us; a 1-byte write at
// 100 kHz: 500 + 5 * 180 = 1400 us.
uint16_t twiTimeoutBound_us(uint8_t length);

#define TWI_TIMEOUT_BASE_US 500u

#endif
