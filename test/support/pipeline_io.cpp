#include "pipeline_io.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/pgmspace.h>

#include "fw_support.h"

static volatile uint32_t g_clockMs;
static volatile uint32_t g_clockUs;   // g_clockMs * 1000, kept by the interrupt: micros() needs no multiply

ISR(TIMER1_COMPA_vect)
{
    g_clockMs = g_clockMs + 1;
    g_clockUs = g_clockUs + 1000u;
}

void fw_clock_begin(void)
{
    TCCR1A = 0;
    TCCR1B = _BV(WGM12) | _BV(CS11);   // CTC on OCR1A, clk/8
    OCR1A = 1999;                      // 2000 counts: 1 ms
    TCNT1 = 0;
    TIFR1 = _BV(OCF1A);
    TIMSK1 = _BV(OCIE1A);
}

uint32_t fw_millis(void)
{
    const uint8_t sreg = SREG;
    cli();
    const uint32_t ms = g_clockMs;
    SREG = sreg;
    return ms;
}

// Microseconds since the clock started: milliseconds from the compare
// interrupt plus TCNT1 at 0.5 us a count; a compare flag not yet serviced
// adds its millisecond.
extern "C" unsigned long micros(void)
{
    const uint8_t sreg = SREG;
    cli();
    uint32_t us = g_clockUs;
    const uint16_t t = TCNT1;
    if ((TIFR1 & _BV(OCF1A)) && t < 1000u) us += 1000u;
    SREG = sreg;
    return us + (t >> 1);
}

void fw_print_header(void)
{
    fw_puts_P(PSTR("t_ms,roll,pitch,yaw,alpha,beta,mu,x_sum,y_sum,z_sum,lin_x,lin_y,lin_z,"
                   "vel_x,vel_y,vel_z,pos_x,pos_y,pos_z,flags,samples,dropped,errors,"
                   "lost,recoveries,resets,badid,freezes,repeats,outliers,noint,polled,stale,timeouts\n"));
}

static void field(int32_t v)
{
    fw_put_i32(v);
    fw_putc(',');
}

void fw_print_row(const MotionResult &r, const MPU6050Gravity &imu)
{
    field((int32_t)r.t_ms);
    field(r.roll_cdeg);
    field(r.pitch_cdeg);
    field(r.yaw_cdeg);
    field(r.alpha_cdeg);
    field(r.beta_cdeg);
    field(r.mu_cdeg);
    field(r.xSum_mg);
    field(r.ySum_mg);
    field(r.zSum_mg);
    field(r.linX_mg);
    field(r.linY_mg);
    field(r.linZ_mg);
    field(r.velX_mm_s);
    field(r.velY_mm_s);
    field(r.velZ_mm_s);
    field(r.posX_mm);
    field(r.posY_mm);
    field(r.posZ_mm);
    field(r.flags);
    field((int32_t)imu.processedSamples());
    field((int32_t)imu.droppedSamples());
    field(imu.errorCount());
    const PipelineFaults &f = imu.faults();
    field(f.lost);
    field(f.recoveries);
    field(f.resets);
    field(f.badId);
    field(f.freezes);
    field(f.repeats);
    field(f.outliers);
    field(f.noInt);
    field(f.polled);
    field(f.stale);
    fw_put_u32(f.timeouts);
    fw_newline();
}
