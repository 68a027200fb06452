//! UTAK's senses (III.2.2): the foveated retina, touch, and the impressions computed at every
//! halt.
