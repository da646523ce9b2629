#pragma once
#define HYBRIDYN_GEN_VERSION "0.2.0"
