#pragma once
#define HYBRIDYN_GEN_VERSION "0.5.0"
