// prismgen_tension: tension-sensor board for the prismgen rig (Arduino Uno).
//
// Speaks the line protocol of docs/hardware.md (prismgen/hardware/lineproto.py):
//   board -> host   $T,<board>,<seq>,<ms>,<c0>,...,<c6>*CCCC     one sample per line
//                   #HELLO,prismgen-tension,2,<board>,<nch>,<rate>,<fw>*CCCC   after reset
//                   #OK,<CMD>*CCCC   #ERR,<CMD>,<reason>*CCCC
//   host -> board   START | STOP | RATE <hz> | INFO   (one per line, LF-terminated)
//   CCCC = CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final XOR;
//   "123456789" -> 29B1) of all characters between the leading '$'/'#' and '*', four
//   upper-case hex digits. Protocol 1 used an XOR, which accepts swapped digits.
//
// Seven load cells, six analog inputs: an Uno has only A0-A5, so the seven Flintec Y1
// bridges are not read through the analog pins. FRONTEND_HX711 (default): one HX711
// 24-bit bridge ADC per load cell, all sharing one clock line (SCK on D2) with their
// data lines on D3..D9; one clock burst reads all seven at the same instant. With the
// HX711 RATE pin high they convert at 80 SPS, so RATE above 80 is refused.
// FRONTEND_ANALOG_MUX: the paper's arrangement (an amplifier module per load cell,
// 0-5 V out) through a CD74HC4051 8:1 analog multiplexer into A0, select lines on
// D10..D12; 10-bit counts, channels read one after another (~0.12 ms each).
//
// Opening the USB serial port resets the Uno (DTR); the banner tells the host we are up.
// After reset the board is idle until START.

#define FRONTEND_HX711 1
// #define FRONTEND_ANALOG_MUX 1

const uint8_t BOARD_ID = 1;
const uint8_t NCH = 7;
const char FW[] = "2.0";
const uint8_t PROTOCOL = 2;
const uint32_t BAUD = 115200;

#if defined(FRONTEND_HX711)
const uint8_t PIN_SCK = 2;
const uint8_t PIN_DOUT[NCH] = {3, 4, 5, 6, 7, 8, 9};
const float MAX_RATE_HZ = 80.0;
#else
const uint8_t PIN_MUX_IN = A0;
const uint8_t PIN_SEL[3] = {10, 11, 12};
const float MAX_RATE_HZ = 500.0;
#endif

static bool streaming = false;
static float rate_hz = 10.0;
static uint32_t period_us = 100000UL;
static uint32_t next_us = 0;
static uint16_t seq = 0;
static long counts[NCH];
static char cmd[32];
static uint8_t cmd_len = 0;
static char line[120];

// ---- output with checksum -------------------------------------------------------------
static uint16_t crc16_ccitt(const char *p) {
  uint16_t crc = 0xFFFF;
  for (; *p; ++p) {
    crc ^= (uint16_t)(uint8_t)*p << 8;
    for (uint8_t b = 0; b < 8; ++b) crc = (crc & 0x8000) ? (crc << 1) ^ 0x1021 : crc << 1;
  }
  return crc;
}

static void send_framed(char lead, const char *payload) {
  char tail[8];
  snprintf(tail, sizeof tail, "*%04X\r\n", crc16_ccitt(payload));
  Serial.write(lead);
  Serial.print(payload);
  Serial.print(tail);
}

static void send_banner() {
  char rate[12];
  dtostrf(rate_hz, 1, 0, rate);
  snprintf(line, sizeof line, "HELLO,prismgen-tension,%u,%u,%u,%s,%s", PROTOCOL, BOARD_ID, NCH,
           rate, FW);
  send_framed('#', line);
}

static void reply(const char *name, bool ok, const char *reason) {
  if (ok) snprintf(line, sizeof line, "OK,%s", name);
  else snprintf(line, sizeof line, "ERR,%s,%s", name, reason);
  send_framed('#', line);
}

// ---- front ends ------------------------------------------------------------------------
#if defined(FRONTEND_HX711)
static bool frontend_ready() {
  for (uint8_t i = 0; i < NCH; ++i)
    if (digitalRead(PIN_DOUT[i]) == HIGH) return false;  // DOUT low = conversion ready
  return true;
}

static void frontend_read() {
  long v[NCH] = {0};
  noInterrupts();  // SCK high for > 60 us powers the HX711 down
  for (uint8_t bit = 0; bit < 24; ++bit) {
    digitalWrite(PIN_SCK, HIGH);
    delayMicroseconds(1);
    for (uint8_t i = 0; i < NCH; ++i) v[i] = (v[i] << 1) | digitalRead(PIN_DOUT[i]);
    digitalWrite(PIN_SCK, LOW);
    delayMicroseconds(1);
  }
  digitalWrite(PIN_SCK, HIGH);  // 25th pulse: channel A, gain 128 for the next conversion
  delayMicroseconds(1);
  digitalWrite(PIN_SCK, LOW);
  interrupts();
  for (uint8_t i = 0; i < NCH; ++i) counts[i] = (v[i] & 0x800000L) ? (v[i] | 0xFF000000L) : v[i];
}

static void frontend_setup() {
  pinMode(PIN_SCK, OUTPUT);
  digitalWrite(PIN_SCK, LOW);
  for (uint8_t i = 0; i < NCH; ++i) pinMode(PIN_DOUT[i], INPUT);
}
#else
static bool frontend_ready() { return true; }

static void frontend_read() {
  for (uint8_t i = 0; i < NCH; ++i) {
    for (uint8_t b = 0; b < 3; ++b) digitalWrite(PIN_SEL[b], (i >> b) & 1);
    delayMicroseconds(10);  // let the mux and the ADC sample-and-hold settle
    analogRead(PIN_MUX_IN);  // discard: first conversion after switching
    counts[i] = analogRead(PIN_MUX_IN);
  }
}

static void frontend_setup() {
  for (uint8_t b = 0; b < 3; ++b) pinMode(PIN_SEL[b], OUTPUT);
}
#endif

// ---- commands ----------------------------------------------------------------------------
static void handle_command(char *text) {
  char *arg = strchr(text, ' ');
  if (arg) *arg++ = '\0';
  for (char *p = text; *p; ++p) *p = toupper(*p);
  if (!strcmp(text, "START")) {
    streaming = true;
    next_us = micros();
    reply("START", true, "");
  } else if (!strcmp(text, "STOP")) {
    streaming = false;
    reply("STOP", true, "");
  } else if (!strcmp(text, "INFO")) {
    send_banner();
  } else if (!strcmp(text, "RATE")) {
    float r = arg ? atof(arg) : 0.0;
    if (r <= 0.0 || r > MAX_RATE_HZ) {
      reply("RATE", false, "rate out of range");
    } else {
      rate_hz = r;
      period_us = (uint32_t)(1e6 / r);
      reply("RATE", true, "");
    }
  } else if (text[0]) {
    reply(text, false, "unknown command");
  }
}

static void poll_serial() {
  while (Serial.available()) {
    char c = Serial.read();
    if (c == '\n' || c == '\r') {
      cmd[cmd_len] = '\0';
      if (cmd_len) handle_command(cmd);
      cmd_len = 0;
    } else if (cmd_len < sizeof cmd - 1) {
      cmd[cmd_len++] = c;
    }
  }
}

static void send_sample() {
  int n = snprintf(line, sizeof line, "T,%u,%u,%lu", BOARD_ID, seq, (unsigned long)millis());
  for (uint8_t i = 0; i < NCH && n < (int)sizeof line; ++i)
    n += snprintf(line + n, sizeof line - n, ",%ld", counts[i]);
  send_framed('$', line);
  ++seq;  // uint16_t: wraps at 65536 like the protocol says
}

void setup() {
  Serial.begin(BAUD);
  frontend_setup();
  send_banner();
}

void loop() {
  poll_serial();
  if (!streaming) return;
  if ((int32_t)(micros() - next_us) < 0) return;
  if (!frontend_ready()) return;
  frontend_read();
  send_sample();
  next_us += period_us;
  if ((int32_t)(micros() - next_us) > (int32_t)period_us) next_us = micros();  // overrun
}
