// The whole Harris corner detector of thesis chapter 4 in one effect, for chaining the
// techniques in order (each reads the previous one's output as inputImage):
//   aLive_GreyConversion -> aLive_PrewittProducts -> aLive_HorizontalConvolution
//   -> aLive_VerticalConvolution -> aLive_Cornerness -> aLive_CornerSelection
#include "grey.fx"
#include "prewitt.fx"
#include "gaussian.fx"
#include "harris.fx"
