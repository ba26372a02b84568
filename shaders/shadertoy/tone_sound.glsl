// A Sound pass as the site has one: mainSound gives the stereo sample at
// sample index samp, time seconds in.
vec2 mainSound(int samp, float time)
{
    return chord(time);
}
