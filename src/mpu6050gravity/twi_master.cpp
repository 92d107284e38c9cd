// Interrupt-driven TWI master: see twi_master.h for the contract.
//
// References: ATmega328P datasheet (DS40002061A), chapter 22 "2-wire Serial
// Interface": 22.5.2 bit rate, 22.6 using the TWI, 22.7 transmission modes
// and Tables 22-2 (master transmitter) / 22-3 (master receiver) for the
// status codes, 22.9 register description (TWCR, TWSR, TWBR, TWDR).
#include "mpu6050gravity/twi_master.h"

#include <avr/io.h>
#include <avr/interrupt.h>

namespace {

// TWSR status codes (TWSR & 0xF8), datasheet Tables 22-2 and 22-3.
const uint8_t kStStart = 0x08;
const uint8_t kStRepStart = 0x10;
const uint8_t kStSlawAck = 0x18;
const uint8_t kStSlawNack = 0x20;
const uint8_t kStDataAck = 0x28;
const uint8_t kStDataNack = 0x30;
const uint8_t kStArbLost = 0x38;
const uint8_t kStSlarAck = 0x40;
const uint8_t kStSlarNack = 0x48;
const uint8_t kStRxAck = 0x50;
const uint8_t kStRxNack = 0x58;
const uint8_t kStBusError = 0x00;
const uint8_t kStNoInfo = 0xF8;

// TWCR commands. TWINT is cleared by writing a one (22.9.2); TWIE stays on
// while a transaction runs so every step comes back through TWI_vect.
const uint8_t kCmdNext = _BV(TWINT) | _BV(TWEN) | _BV(TWIE);   // send TWDR / receive and NACK
const uint8_t kCmdNextAck = kCmdNext | _BV(TWEA);              // receive and ACK
const uint8_t kCmdStart = kCmdNext | _BV(TWSTA);
const uint8_t kCmdStop = _BV(TWINT) | _BV(TWEN) | _BV(TWSTO);
const uint8_t kCmdRelease = _BV(TWINT) | _BV(TWEN);            // after arbitration loss: back to idle

// Where the state machine is: which event the next TWI interrupt reports.
enum Phase : uint8_t {
    PhIdle = 0,
    PhStart,      // START requested, expecting 0x08
    PhAddrW,      // SLA+W sent, expecting 0x18 (ACK) / 0x20 (NACK)
    PhTxData,     // register or data byte sent, expecting 0x28 / 0x30
    PhRepStart,   // repeated START requested, expecting 0x10
    PhAddrR,      // SLA+R sent, expecting 0x40 / 0x48
    PhRxData      // receiving, expecting 0x50 / 0x58
};

struct TwiState {
    volatile uint8_t phase;
    volatile TwiStatus result;
    uint8_t sla;           // 7-bit address
    uint8_t reg;
    bool isRead;
    bool started;          // twiBegin() done
    uint8_t length;
    volatile uint8_t index;
    uint8_t *buffer;       // read destination, or write source (cast back to const)
    TwiCallback done;
    void *context;
    uint16_t checks;
    uint8_t lastHwX;       // twiLastHardwareStatus() XOR kStNoInfo (0: no error yet)
    TwiClock clock;        // Standard100kHz until twiBegin(): the longer time-out bound
};

// Every byte zero, so the state needs no initial data in flash (it is placed
// with the zeroed variables): hence lastHwX.
TwiState s = {PhIdle, TwiStatus::Ok, 0, 0, false, false, 0, 0, nullptr,
              nullptr, nullptr, 0, 0, TwiClock::Standard100kHz};

// TWBR for a given SCL frequency with TWPS = 0 (datasheet 22.5.2):
// SCL = F_CPU / (16 + 2 TWBR)  =>  TWBR = (F_CPU / SCL - 16) / 2.
constexpr uint32_t twbrFor(uint32_t scl) { return (F_CPU / scl - 16u) / 2u; }
static_assert(F_CPU / 400000UL >= 16u, "F_CPU too low for a 400 kHz TWI clock (needs >= 6.4 MHz)");
static_assert(twbrFor(100000UL) <= 255u, "F_CPU too high for TWBR at 100 kHz with TWPS = 0");
static_assert(F_CPU != 16000000UL || (twbrFor(400000UL) == 12u && twbrFor(100000UL) == 72u),
              "TWBR must be 12 (400 kHz) and 72 (100 kHz) at 16 MHz");

// One poll of the blocking wait: 4 us of CPU cycles, minus the loop's own
// cost (12 cycles with avr-gcc 5.4 -Os: volatile load and test, two 16-bit
// tests/decrements, branches; the delay loop rounds to 3-cycle steps).
// test/driver/test_timeout.py checks the wait against the bound in cycles.
const uint16_t kPollUs = 4;
const uint32_t kPollCycles = (F_CPU / 1000000UL) * kPollUs - 12u;

// Reset the TWI unit: TWEN = 0 aborts any transfer and releases SDA/SCL
// (22.9.2), then enable it again, idle, interrupt off.
void hwReset()
{
    TWCR = 0;
    TWCR = _BV(TWEN);
}

// End the transaction (in the ISR, or with interrupts disabled): record the
// result, go idle first so that the callback may start the next one.
void finish(TwiStatus result)
{
    TwiCallback cb = s.done;
    void *ctx = s.context;
    s.done = nullptr;
    s.result = result;
    s.phase = PhIdle;
    if (cb) cb(result, ctx);
}

void fail(TwiStatus result, uint8_t hw)
{
    s.lastHwX = static_cast<uint8_t>(hw ^ kStNoInfo);
    finish(result);
}

// Abort with the bus in an unknown state: send a STOP if it can be sent
// (22.9.2: TWSTO with TWINT releases the bus even after a bus error), then
// reset the unit. No TWDR write is needed: TWSTO takes precedence.
void abortTransfer(TwiStatus result, uint8_t hw)
{
    TWCR = kCmdStop;
    hwReset();
    fail(result, hw);
}

// A STOP is still being sent after the last transaction (TWSTO clears
// itself once it is on the bus: one SCL period, 10 us at 100 kHz). Wait for
// it at most about 64 us (64 loops of >= 16 cycles), then reset the unit
// rather than start a transaction on top of it.
void waitStopSent()
{
    for (uint8_t i = 0; i < 64u && (TWCR & _BV(TWSTO)); ++i) {
        __builtin_avr_delay_cycles(F_CPU / 1000000UL);
    }
    if (TWCR & _BV(TWSTO)) hwReset();
}

TwiStatus start(uint8_t address, uint8_t reg, uint8_t *buffer, uint8_t length, bool isRead,
                TwiCallback done, void *context)
{
    if (!s.started) return TwiStatus::NotStarted;
    if (address > 0x7F || (length != 0 && buffer == nullptr) || (isRead && length == 0)) {
        return TwiStatus::BadArgument;
    }
    const uint8_t sreg = SREG;
    cli();
    if (s.phase != PhIdle) {
        SREG = sreg;
        return TwiStatus::Busy;
    }
    waitStopSent();
    s.sla = address;
    s.reg = reg;
    s.isRead = isRead;
    s.buffer = buffer;
    s.length = length;
    s.index = 0;
    s.done = done;
    s.context = context;
    s.checks = 0;
    s.result = TwiStatus::Pending;
    s.phase = PhStart;
    TWCR = kCmdStart;
    SREG = sreg;
    return TwiStatus::Ok;
}

// Abort the running transaction, if any, with `result`. Interrupts off.
bool abortRunning(TwiStatus result)
{
    if (s.phase == PhIdle) return false;
    abortTransfer(result, static_cast<uint8_t>(TWSR & 0xF8));
    return true;
}

TwiStatus waitIdle(uint16_t bound_us)
{
    uint16_t polls = static_cast<uint16_t>((bound_us + kPollUs - 1u) / kPollUs);
    while (s.phase != PhIdle) {
        if (polls == 0) {
            const uint8_t sreg = SREG;
            cli();
            abortRunning(TwiStatus::Timeout);
            SREG = sreg;
            break;
        }
        --polls;
        __builtin_avr_delay_cycles(kPollCycles);
    }
    return s.result;
}

TwiStatus blocking(uint8_t address, uint8_t reg, uint8_t *buffer, uint8_t length, bool isRead)
{
    if (!s.started) return TwiStatus::NotStarted;
    if (!(SREG & _BV(SREG_I))) return TwiStatus::InterruptsOff;
    const uint16_t bound = twiTimeoutBound_us(length);
    // Let a transaction started elsewhere end (it owns its own bound; do not
    // abort it, just give up with Busy).
    uint16_t polls = static_cast<uint16_t>((bound + kPollUs - 1u) / kPollUs);
    while (s.phase != PhIdle) {
        if (polls == 0) return TwiStatus::Busy;
        --polls;
        __builtin_avr_delay_cycles(kPollCycles);
    }
    const TwiStatus st = start(address, reg, buffer, length, isRead, nullptr, nullptr);
    if (st != TwiStatus::Ok) return st;
    return waitIdle(bound);
}

}  // namespace

// The state machine. One call per TWINT (datasheet 22.6: the application
// reads TWSR, writes TWDR/TWCR, and clears TWINT to start the next step).
namespace {
inline __attribute__((always_inline)) void twiStep()
{
    const uint8_t st = TWSR & 0xF8;
    switch (s.phase) {
    case PhStart:
        if (st == kStStart) {
            TWDR = static_cast<uint8_t>(s.sla << 1);   // SLA+W
            TWCR = kCmdNext;
            s.phase = PhAddrW;
            return;
        }
        break;
    case PhAddrW:
        // simavr 1.6 reports 0x28 after SLA+W ACK and 0x30 after SLA+W NACK
        // (its issue 137) instead of 0x18/0x20: in this phase the only byte
        // on the bus is the address, so both codes mean the address result.
        if (st == kStSlawAck || st == kStDataAck) {
            TWDR = s.reg;
            TWCR = kCmdNext;
            s.phase = PhTxData;
            return;
        }
        if (st == kStSlawNack || st == kStDataNack) {
            TWCR = kCmdStop;
            fail(TwiStatus::AddressNack, st);
            return;
        }
        break;
    case PhTxData:
        if (st == kStDataAck) {
            if (s.isRead) {
                TWCR = kCmdStart;                       // repeated START, keep the bus
                s.phase = PhRepStart;
            } else if (s.index < s.length) {
                TWDR = s.buffer[s.index];
                s.index = static_cast<uint8_t>(s.index + 1);
                TWCR = kCmdNext;
            } else {
                TWCR = kCmdStop;
                finish(TwiStatus::Ok);
            }
            return;
        }
        if (st == kStDataNack) {
            TWCR = kCmdStop;
            fail(TwiStatus::DataNack, st);
            return;
        }
        break;
    case PhRepStart:
        if (st == kStRepStart) {
            TWDR = static_cast<uint8_t>((s.sla << 1) | 1u);   // SLA+R
            TWCR = kCmdNext;
            s.phase = PhAddrR;
            return;
        }
        break;
    case PhAddrR:
        if (st == kStSlarAck) {
            // ACK every byte but the last (Table 22-3).
            TWCR = s.length > 1 ? kCmdNextAck : kCmdNext;
            s.phase = PhRxData;
            return;
        }
        if (st == kStSlarNack) {
            TWCR = kCmdStop;
            fail(TwiStatus::AddressNack, st);
            return;
        }
        break;
    case PhRxData:
        if ((st == kStRxAck || st == kStRxNack) && s.index < s.length) {
            const uint8_t i = s.index;
            s.buffer[i] = TWDR;
            s.index = static_cast<uint8_t>(i + 1);
            if (st == kStRxNack) {
                TWCR = kCmdStop;
                // The device may only see NACK after the last byte; an
                // early 0x58 would mean a short read.
                if (s.index == s.length) {
                    finish(TwiStatus::Ok);
                } else {
                    fail(TwiStatus::UnexpectedState, st);
                }
            } else {
                TWCR = (s.length - s.index) > 1 ? kCmdNextAck : kCmdNext;
            }
            return;
        }
        break;
    default:
        // TWINT while idle: a stale flag after an abort. Switch the
        // interrupt off; the next start clears the flag.
        TWCR = _BV(TWEN);
        return;
    }
    // Whatever the phase: bus error, arbitration loss, or a code this phase
    // cannot produce.
    if (st == kStBusError) {
        abortTransfer(TwiStatus::BusError, st);
    } else if (st == kStArbLost) {
        TWCR = kCmdRelease;   // 22.7: the bus is released; no STOP is ours to send
        fail(TwiStatus::ArbitrationLost, st);
    } else {
        abortTransfer(TwiStatus::UnexpectedState, st);
    }
}
}  // namespace

// The TWI interrupt, in two parts. A 14-byte read takes 19 interrupts and
// all but the last follow the protocol's expected path (Tables 22-2, 22-3):
// START sent (0x08) -> SLA+W; SLA+W ACKed (0x18, or 0x28 from simavr) ->
// the register; register ACKed (0x28) on a read -> repeated START; 0x10 ->
// SLA+R; SLA+R ACKed (0x40) -> receive; a byte received and ACKed (0x50)
// with more to come -> store it, ACK or NACK the next. Those steps run in a
// short handler that saves five registers (about 60-70 cycles with entry
// and reti, where the general handler saves thirteen for its calls and
// costs about 110). Anything else (another status, the last byte, a write's
// data, an error) restores those registers and jumps to the general
// handler, which starts over as if entered from the vector, so that one
// code path (twiStep) decides every case the short one does not take; on
// the steps both take they do the same. SREG, r24, r25, r30, r31 are
// saved; r1 is not assumed zero.
extern "C" void twi_isr_general() __attribute__((naked, used, externally_visible));

ISR(TWI_vect, ISR_NAKED)
{
    asm volatile(
        "push r24\n\t"
        "in r24, __SREG__\n\t"
        "push r24\n\t"
        "push r25\n\t"
        "push r30\n\t"
        "push r31\n\t"
        "lds r25, %[twsr]\n\t"
        "andi r25, 0xF8\n\t"            // r25 = status
        "lds r24, %[phase]\n\t"
        "cpi r24, %[phRx]\n\t"
        "brne 5f\n\t"
        // A byte received and ACKed, not the last: store it (first: 13 of
        // a 14-byte read's 19 interrupts).
        "cpi r25, %[stRxAck]\n\t"
        "brne 99f\n\t"
        "lds r24, %[index]\n\t"
        "lds r25, %[length]\n\t"
        "subi r25, 1\n\t"               // r25 = length - 1
        "brcs 99f\n\t"                  // length 0: the general handler
        "cp r24, r25\n\t"
        "brsh 99f\n\t"                  // index >= length - 1: the last byte, or none
        "sub r25, r24\n\t"              // r25 = bytes left after this one (>= 1)
        "lds r30, %[buf]\n\t"
        "lds r31, %[buf]+1\n\t"
        "add r30, r24\n\t"
        "brcc 61f\n\t"
        "subi r31, 0xFF\n"               // + carry
        "61:\n\t"
        "subi r24, 0xFF\n\t"            // ++index
        "sts %[index], r24\n\t"
        "lds r24, %[twdr]\n\t"
        "st Z, r24\n\t"                 // buffer[index], read before TWCR starts the next byte
        "ldi r24, %[ack]\n\t"
        "cpi r25, 2\n\t"
        "brsh 62f\n\t"
        "ldi r24, %[nack]\n"
        "62:\n\t"
        "sts %[twcr], r24\n\t"
        "pop r31\n\t"
        "pop r30\n\t"
        "pop r25\n\t"
        "pop r24\n\t"
        "out __SREG__, r24\n\t"
        "pop r24\n\t"
        "reti\n"
        // Everything else: the general handler.
        "99:\n\t"
        "pop r31\n\t"
        "pop r30\n\t"
        "pop r25\n\t"
        "pop r24\n\t"
        "out __SREG__, r24\n\t"
        "pop r24\n\t"
        "jmp twi_isr_general\n"
        "5:\n\t"
        "cpi r24, %[phStart]\n\t"
        "breq 10f\n\t"
        "cpi r24, %[phAddrW]\n\t"
        "breq 20f\n\t"
        "cpi r24, %[phTx]\n\t"
        "breq 30f\n\t"
        "cpi r24, %[phRep]\n\t"
        "breq 40f\n\t"
        "cpi r24, %[phAddrR]\n\t"
        "breq 50f\n\t"
        "rjmp 99b\n"
        // START sent: SLA+W.
        "10:\n\t"
        "cpi r25, %[stStart]\n\t"
        "brne 99b\n\t"
        "lds r24, %[sla]\n\t"
        "lsl r24\n\t"
        "sts %[twdr], r24\n\t"
        "ldi r24, %[phAddrW]\n\t"
        "rjmp 90f\n"
        // SLA+W ACKed: the register address.
        "20:\n\t"
        "cpi r25, %[stSlawAck]\n\t"
        "breq 21f\n\t"
        "cpi r25, %[stDataAck]\n\t"
        "brne 99b\n"
        "21:\n\t"
        "lds r24, %[reg]\n\t"
        "sts %[twdr], r24\n\t"
        "ldi r24, %[phTx]\n\t"
        "rjmp 90f\n"
        // Register ACKed on a read: repeated START (a write's data: general).
        "30:\n\t"
        "cpi r25, %[stDataAck]\n\t"
        "brne 98f\n\t"
        "lds r24, %[isRead]\n\t"
        "tst r24\n\t"
        "breq 98f\n\t"
        "ldi r24, %[phRep]\n\t"
        "sts %[phase], r24\n\t"
        "ldi r24, %[cmdStart]\n\t"
        "rjmp 91f\n"
        // Repeated START sent: SLA+R.
        "40:\n\t"
        "cpi r25, %[stRepStart]\n\t"
        "brne 98f\n\t"
        "lds r24, %[sla]\n\t"
        "lsl r24\n\t"
        "ori r24, 1\n\t"
        "sts %[twdr], r24\n\t"
        "ldi r24, %[phAddrR]\n\t"
        "rjmp 90f\n"
        // SLA+R ACKed: receive, ACK unless one byte only.
        "50:\n\t"
        "cpi r25, %[stSlarAck]\n\t"
        "brne 98f\n\t"
        "ldi r24, %[phRx]\n\t"
        "sts %[phase], r24\n\t"
        "lds r25, %[length]\n\t"
        "ldi r24, %[ack]\n\t"
        "cpi r25, 2\n\t"
        "brsh 91f\n\t"
        "ldi r24, %[nack]\n\t"
        "rjmp 91f\n"
        // Within branch range of the blocks above: on to the general handler.
        "98:\n\t"
        "rjmp 99b\n"
        // TWDR written: phase = r24, then send (TWINT cleared).
        "90:\n\t"
        "sts %[phase], r24\n\t"
        "ldi r24, %[next]\n"
        // TWCR = r24 and return.
        "91:\n\t"
        "sts %[twcr], r24\n\t"
        "pop r31\n\t"
        "pop r30\n\t"
        "pop r25\n\t"
        "pop r24\n\t"
        "out __SREG__, r24\n\t"
        "pop r24\n\t"
        "reti\n\t"
        :
        : [phase] "i"(&s.phase), [index] "i"(&s.index), [length] "i"(&s.length), [buf] "i"(&s.buffer),
          [sla] "i"(&s.sla), [reg] "i"(&s.reg), [isRead] "i"(&s.isRead),
          [twsr] "n"(_SFR_MEM_ADDR(TWSR)), [twdr] "n"(_SFR_MEM_ADDR(TWDR)), [twcr] "n"(_SFR_MEM_ADDR(TWCR)),
          [phStart] "n"(PhStart), [phAddrW] "n"(PhAddrW), [phTx] "n"(PhTxData), [phRep] "n"(PhRepStart),
          [phAddrR] "n"(PhAddrR), [phRx] "n"(PhRxData),
          [stStart] "n"(kStStart), [stRepStart] "n"(kStRepStart), [stSlawAck] "n"(kStSlawAck),
          [stDataAck] "n"(kStDataAck), [stSlarAck] "n"(kStSlarAck), [stRxAck] "n"(kStRxAck),
          [ack] "n"(kCmdNextAck), [nack] "n"(kCmdNext), [next] "n"(kCmdNext), [cmdStart] "n"(kCmdStart));
}

// The general handler: entered only by the jump above, with the registers
// as the interrupt found them. It saves what a C call may clobber (r0, r1,
// SREG, r18-r27, r30, r31), runs twiStep() out of line and returns from the
// interrupt. Written out rather than as a signal function, whose name the
// compiler would take for a misspelled vector (a warning in link-time
// optimised builds, where a pragma no longer reaches it).
extern "C" void twi_step_general() __attribute__((used, externally_visible, noinline));
void twi_step_general()
{
    twiStep();
}

void twi_isr_general()
{
    asm volatile(
        "push r1\n\t"
        "push r0\n\t"
        "in r0, __SREG__\n\t"
        "push r0\n\t"
        "clr r1\n\t"
        "push r18\n\t"
        "push r19\n\t"
        "push r20\n\t"
        "push r21\n\t"
        "push r22\n\t"
        "push r23\n\t"
        "push r24\n\t"
        "push r25\n\t"
        "push r26\n\t"
        "push r27\n\t"
        "push r30\n\t"
        "push r31\n\t"
        "call twi_step_general\n\t"
        "pop r31\n\t"
        "pop r30\n\t"
        "pop r27\n\t"
        "pop r26\n\t"
        "pop r25\n\t"
        "pop r24\n\t"
        "pop r23\n\t"
        "pop r22\n\t"
        "pop r21\n\t"
        "pop r20\n\t"
        "pop r19\n\t"
        "pop r18\n\t"
        "pop r0\n\t"
        "out __SREG__, r0\n\t"
        "pop r0\n\t"
        "pop r1\n\t"
        "reti\n\t");
}

void twiBegin(TwiClock clock, bool internalPullups)
{
    const uint8_t sreg = SREG;
    cli();
    abortRunning(TwiStatus::Timeout);
#if defined(__AVR_ATmega2560__) || defined(__AVR_ATmega1280__) || defined(__AVR_ATmega32U4__)
    // Mega: SDA = PD1 (pin 20), SCL = PD0 (pin 21); ATmega32U4 (Leonardo,
    // Micro): SDA = PD1 (pin 2), SCL = PD0 (pin 3).
    if (internalPullups) {
        PORTD |= _BV(PD0) | _BV(PD1);
    } else {
        PORTD &= static_cast<uint8_t>(~(_BV(PD0) | _BV(PD1)));
    }
#else
    // UNO: SDA = PC4 (A4), SCL = PC5 (A5).
    if (internalPullups) {
        PORTC |= _BV(PC4) | _BV(PC5);
    } else {
        PORTC &= static_cast<uint8_t>(~(_BV(PC4) | _BV(PC5)));
    }
#endif
    TWSR = 0;   // TWPS = 0: prescaler 1
    TWBR = static_cast<uint8_t>(clock == TwiClock::Standard100kHz ? twbrFor(100000UL)
                                                                   : twbrFor(400000UL));
    s.clock = clock;
    hwReset();
    s.started = true;
    SREG = sreg;
}

void twiEnd()
{
    const uint8_t sreg = SREG;
    cli();
    abortRunning(TwiStatus::Timeout);
    TWCR = 0;
    s.started = false;
    SREG = sreg;
}

TwiStatus twiStartWrite(uint8_t address, uint8_t reg, const uint8_t *data, uint8_t length,
                        TwiCallback done, void *context)
{
    // The buffer is only read in a write; the cast keeps one pointer field.
    return start(address, reg, const_cast<uint8_t *>(data), length, false, done, context);
}

TwiStatus twiStartRead(uint8_t address, uint8_t reg, uint8_t *buffer, uint8_t length,
                       TwiCallback done, void *context)
{
    return start(address, reg, buffer, length, true, done, context);
}

TwiStatus twiResult() { return s.result; }

bool twiBusy() { return s.phase != PhIdle; }

TwiStatus twiCheckTimeout(uint16_t maxChecks)
{
    const uint8_t sreg = SREG;
    cli();
    if (s.phase != PhIdle) {
        if (s.checks >= maxChecks) {
            abortRunning(TwiStatus::Timeout);
        } else {
            ++s.checks;
        }
    }
    const TwiStatus r = s.result;
    SREG = sreg;
    return r;
}

TwiStatus twiAbort()
{
    const uint8_t sreg = SREG;
    cli();
    abortRunning(TwiStatus::Timeout);
    const TwiStatus r = s.result;
    SREG = sreg;
    return r;
}

uint8_t twiLastHardwareStatus() { return static_cast<uint8_t>(s.lastHwX ^ kStNoInfo); }

uint16_t twiTimeoutBound_us(uint8_t length)
{
    // 9 SCL periods per byte (8 data + ACK), doubled for margin; 4 extra
    // bytes: SLA+W, reg, SLA+R and the START/STOP conditions.
    const uint16_t perByte = s.clock == TwiClock::Standard100kHz ? 180u : 45u;
    return static_cast<uint16_t>(TWI_TIMEOUT_BASE_US + (static_cast<uint16_t>(length) + 4u) * perByte);
}

TwiStatus twiWrite(uint8_t address, uint8_t reg, const uint8_t *data, uint8_t length)
{
    return blocking(address, reg, const_cast<uint8_t *>(data), length, false);
}

TwiStatus twiRead(uint8_t address, uint8_t reg, uint8_t *buffer, uint8_t length)
{
    return blocking(address, reg, buffer, length, true);
}

TwiStatus twiWriteByte(uint8_t address, uint8_t reg, uint8_t value)
{
    return blocking(address, reg, &value, 1, false);
}

TwiStatus twiReadByte(uint8_t address, uint8_t reg, uint8_t &value)
{
    return blocking(address, reg, &value, 1, true);
}
