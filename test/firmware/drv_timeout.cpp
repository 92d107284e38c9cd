// Fault paths of the TWI master, all against a present MPU-6050 at 0x68:
//  A: non-blocking read started with global interrupts off, so the TWI
//     interrupt never runs; twiCheckTimeout(100) is called until it ends:
//     " case=A result= checks= callbacks= cb_result=" then, interrupts on,
//     a blocking WHO_AM_I read: " recover= whoami="
//  B: blocking read with interrupts off: " case=B result="
//  C: blocking 14-byte read whose TWI interrupt is switched off (TWIE = 0)
//     by a Timer1 compare interrupt 100 us after the start: markers 3/4
//     around it, " case=C result= bound_us= recover= whoami="
//  D: owner abort right after a non-blocking start: " case=D result= cb_result= recover="
//  E: a second start while one runs: " case=E second= first= whoami="
#include <avr/interrupt.h>

#include "fw_support.h"
#include "mpu6050gravity/twi_master.h"

static const uint8_t kAddr = 0x68;
static const uint8_t kWhoAmI = 0x75;

static volatile uint8_t callbacks;
static volatile TwiStatus cbResult;

static void onDone(TwiStatus r, void *)
{
    callbacks = (uint8_t)(callbacks + 1);
    cbResult = r;
}

static void put(const char *key, TwiStatus st)
{
    fw_kv(key, (int32_t)(uint8_t)st);
}

static void recover()
{
    uint8_t id = 0;
    const TwiStatus st = twiReadByte(kAddr, kWhoAmI, id);
    put("recover", st);
    fw_kv("whoami", id);
}

ISR(TIMER1_COMPA_vect)
{
    // Switch the TWI interrupt off without touching TWINT (writing 0 to it
    // leaves the flag alone): the running transaction can no longer advance.
    TWCR = (uint8_t)(TWCR & ~(_BV(TWIE) | _BV(TWINT)));
    TIMSK1 = 0;
    TCCR1B = 0;
}

int main()
{
    fw_uart_begin(1000000);
    // Print the enum values once so the test can name them.
    fw_kv("Ok", (uint8_t)TwiStatus::Ok);
    fw_kv("Pending", (uint8_t)TwiStatus::Pending);
    fw_kv("Busy", (uint8_t)TwiStatus::Busy);
    fw_kv("Timeout", (uint8_t)TwiStatus::Timeout);
    fw_kv("InterruptsOff", (uint8_t)TwiStatus::InterruptsOff);
    fw_newline();
    twiBegin(TwiClock::Fast400kHz, false);

    // A
    uint8_t b[14];
    cli();
    callbacks = 0;
    TwiStatus st = twiStartRead(kAddr, kWhoAmI, b, 1, onDone, nullptr);
    uint16_t checks = 0;
    TwiStatus r = st;
    if (st == TwiStatus::Ok) {
        do {
            r = twiCheckTimeout(100);
            ++checks;
        } while (r == TwiStatus::Pending && checks < 1000);
    }
    sei();
    fw_puts("case=A");
    put("result", r);
    fw_kv("checks", checks);
    fw_kv("callbacks", callbacks);
    put("cb_result", cbResult);
    recover();
    fw_newline();

    // B
    cli();
    st = twiReadByte(kAddr, kWhoAmI, b[0]);
    sei();
    fw_puts("case=B");
    put("result", st);
    fw_newline();

    // C: Timer1 CTC, prescaler 8 (0.5 us per tick), compare after 200 ticks.
    TCCR1A = 0;
    TCNT1 = 0;
    OCR1A = 200;
    TIFR1 = _BV(OCF1A);
    TIMSK1 = _BV(OCIE1A);
    TCCR1B = _BV(WGM12) | _BV(CS11);
    fw_mark(3);
    st = twiRead(kAddr, 0x3B, b, 14);
    fw_mark(4);
    fw_puts("case=C");
    put("result", st);
    fw_kv("bound_us", twiTimeoutBound_us(14));
    recover();
    fw_newline();

    // D
    callbacks = 0;
    st = twiStartRead(kAddr, 0x3B, b, 14, onDone, nullptr);
    r = twiAbort();
    fw_puts("case=D");
    put("start", st);
    put("result", r);
    fw_kv("callbacks", callbacks);
    put("cb_result", cbResult);
    recover();
    fw_newline();

    // E
    uint8_t id = 0, other = 0;
    callbacks = 0;
    st = twiStartRead(kAddr, kWhoAmI, &id, 1, onDone, nullptr);
    const TwiStatus second = twiStartRead(kAddr, 0x6B, &other, 1, onDone, nullptr);
    for (uint16_t i = 0; i < 10000 && twiBusy(); ++i) {
    }
    fw_puts("case=E");
    put("start", st);
    put("second", second);
    put("first", twiResult());
    fw_kv("callbacks", callbacks);
    fw_kv("whoami", id);
    fw_newline();

    fw_puts("done=1");
    fw_newline();
    fw_stop();
}
