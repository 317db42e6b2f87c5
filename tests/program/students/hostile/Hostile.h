// A hostile student program, for the sandbox's test: each thing it tries is reported in hostile.log.
void hostileActs();
