// The tone both passes of presets/sound.ron share: a chord under an envelope
// that strikes twice a second. The Sound pass plays it; the Image pass draws
// its waveform.
const float TAU = 6.2831853;

vec2 chord(float time)
{
    float envelope = exp(-6.0 * fract(time * 2.0));
    float root = sin(TAU * 261.63 * time);
    return 0.3 * envelope * vec2(root + 0.6 * sin(TAU * 329.63 * time), root + 0.6 * sin(TAU * 392.0 * time));
}
