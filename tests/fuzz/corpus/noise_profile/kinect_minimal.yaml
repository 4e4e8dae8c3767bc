model: kinect
matching_width: 640
