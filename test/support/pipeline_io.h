// Shared by the bare-metal pipeline firmware (test/firmware/pipeline.cpp and
// its variants, load.cpp): the 1 ms clock the library takes as micros(),
// and the CSV output contract.
#ifndef PIPELINE_IO_H
#define PIPELINE_IO_H

#include <stdint.h>

#include "MPU6050Gravity.h"

// Timer1 in CTC mode at 1 ms (OCR1A = 1999 at clk/8, ATmega328P 15.11.2).
// Its compare interrupt counts milliseconds and wakes an idle loop, so
// update() runs even when no data-ready interrupt comes. Linking this also
// links micros() (pipeline_io.cpp), which the library uses as its clock.
void fw_clock_begin(void);
// Milliseconds since fw_clock_begin().
uint32_t fw_millis(void);

// The CSV header line and one row of the output contract:
//   t_ms,roll,pitch,yaw,alpha,beta,mu,x_sum,y_sum,z_sum,lin_x,lin_y,lin_z,
//   vel_x,vel_y,vel_z,pos_x,pos_y,pos_z,flags,samples,dropped,errors,
//   lost,recoveries,resets,badid,freezes,repeats,outliers,noint,polled,stale,timeouts
void fw_print_header(void);
void fw_print_row(const MotionResult &r, const MPU6050Gravity &imu);

#endif
