// Includes the file that includes it.
#include "recursive_include.fx" // expected-error {{recursive #include of 'recursive_include.fx'}}
