// The Arduino core and Serial alone, printing an int16 as MinimalPipeline
// does: the part of MinimalPipeline's flash and RAM that is not the library
// (`make bench`: flash_core_bytes, ram_core_bytes).
static int16_t g_count;

void setup()
{
    Serial.begin(115200);
}

void loop()
{
    Serial.println(g_count++);
}
