// Version of liggghts-crush (printed by liggghts-crush -h and written into output headers).
#ifndef CRUSH_MODEL_VERSION_H
#define CRUSH_MODEL_VERSION_H

namespace crush {

const char *version();

}  // namespace crush

#endif
