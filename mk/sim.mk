# The simulator bench: build/mpusim, a simavr program with a virtual MPU-6050.
SIM_SRCS    = $(wildcard sim/*.c)
SIM_HDRS    = $(wildcard sim/*.h)
SIM_CFLAGS  = -std=gnu99 -O2 -g -Wall -Wextra $(shell pkg-config --cflags simavr simavrparts)
SIM_LIBS    = $(shell pkg-config --libs simavr simavrparts) -lelf -lm -lpthread

$(MPUSIM): $(SIM_SRCS) $(SIM_HDRS) | tools-check
	@mkdir -p $(dir $@)
	gcc $(SIM_CFLAGS) $(SIM_SRCS) $(SIM_LIBS) -o $@
