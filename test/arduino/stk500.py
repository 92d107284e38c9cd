"""A board with Optiboot on a pseudo-terminal, for testing `make upload`.

Speaks the part of STK500 version 1 (Atmel AVR061) that avrdude's
`-c arduino` programmer uses with the UNO's bootloader: sync, parameters,
device set-up, programming mode, signature, load address (word address),
program and read page. Records what is written to flash, so a test can
compare it with the firmware image. Signature of the ATmega328P: 1E 95 0F
(datasheet 28.3.1).
"""
import os
import threading
import tty

INSYNC, OK, NOSYNC, EOP = 0x14, 0x10, 0x15, 0x20
SIGNATURE = bytes([0x1E, 0x95, 0x0F])


class FakeBoard:
    def __init__(self, signature=SIGNATURE):
        self.signature = bytes(signature)
        self.master, self.slave = os.openpty()
        tty.setraw(self.slave)
        self.port = os.ttyname(self.slave)
        self.flash = {}          # byte address -> value
        self.commands = []       # command bytes seen, in order
        self.errors = []
        self.addr = 0            # byte address
        self._stop = False
        self._t = threading.Thread(target=self._serve, daemon=True)
        self._t.start()

    def _get(self):
        while not self._stop:
            try:
                b = os.read(self.master, 1)
            except OSError:
                return None
            if b:
                return b[0]
        return None

    def _getn(self, n):
        out = bytearray()
        for _ in range(n):
            b = self._get()
            if b is None:
                return None
            out.append(b)
        return bytes(out)

    def _reply(self, payload=b""):
        os.write(self.master, bytes([INSYNC]) + payload + bytes([OK]))

    def _eop(self, cmd):
        b = self._get()
        if b != EOP:
            self.errors.append("command 0x%02x not ended by 0x20 (got %r)" % (cmd, b))
            os.write(self.master, bytes([NOSYNC]))
            return False
        return True

    def _serve(self):
        while not self._stop:
            c = self._get()
            if c is None:
                return
            self.commands.append(c)
            if c == 0x30:                       # GET_SYNC
                if self._eop(c):
                    self._reply()
            elif c == 0x41:                     # GET_PARAMETER
                p = self._get()
                if self._eop(c):
                    self._reply(bytes([{0x81: 4, 0x82: 4, 0x80: 3}.get(p, 3)]))
            elif c == 0x42:                     # SET_DEVICE: 20 parameters
                self._getn(20)
                if self._eop(c):
                    self._reply()
            elif c == 0x45:                     # SET_DEVICE_EXT: count, count - 1 parameters
                n = self._get()
                self._getn((n or 1) - 1)
                if self._eop(c):
                    self._reply()
            elif c in (0x50, 0x51, 0x52):       # ENTER/LEAVE_PROGMODE, CHIP_ERASE
                if self._eop(c):
                    self._reply()
            elif c == 0x55:                     # LOAD_ADDRESS, little-endian word address
                a = self._getn(2)
                if self._eop(c):
                    self.addr = 2 * (a[0] | a[1] << 8)
                    self._reply()
            elif c == 0x56:                     # UNIVERSAL: 4 bytes, answer 0
                self._getn(4)
                if self._eop(c):
                    self._reply(b"\x00")
            elif c == 0x64:                     # PROG_PAGE: length (big-endian), memtype, data
                h = self._getn(3)
                n = h[0] << 8 | h[1]
                data = self._getn(n)
                if self._eop(c):
                    if h[2] == ord("F"):
                        for i, b in enumerate(data):
                            self.flash[self.addr + i] = b
                    self._reply()
            elif c == 0x74:                     # READ_PAGE
                h = self._getn(3)
                n = h[0] << 8 | h[1]
                if self._eop(c):
                    self._reply(bytes(self.flash.get(self.addr + i, 0xFF) for i in range(n)))
            elif c == 0x75:                     # READ_SIGN
                if self._eop(c):
                    self._reply(self.signature)
            else:
                self.errors.append("unknown command 0x%02x" % c)
                os.write(self.master, bytes([NOSYNC]))

    def close(self):
        self._stop = True
        for fd in (self.slave, self.master):
            try:
                os.close(fd)
            except OSError:
                pass
