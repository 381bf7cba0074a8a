"""What draws a creature or takes it out of gaitforge: stills, video, its walk as glTF, its policy as ONNX.

``stills`` renders bodies at rest (one camera distance, so sizes compare); ``video`` films an episode (MP4, GIF or
MuJoCo's viewer) and a body's start in its world; ``episode`` records one episode's body poses; ``gltf`` writes and
reads them as a glTF 2.0 animation; ``onnx_export`` writes the final policy as one ONNX graph; ``replay`` is the
report's three.js player.  Episodes run in ``sim.episodes``; frames are drawn by ``render``.
"""
